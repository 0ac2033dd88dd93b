# expect: bad_unclosed.yaml:3:16: error: expected ')' to close '(' at 3:7 but found end of expression
task: t
tree: (a THEN b
