# expect: bad_empty_parens.yaml:3:15: error: empty parentheses opened at 3:14
task: t
tree: a THEN ()
