# expect: bad_while3_infix.yaml:3:9: error: WHILE at 3:9 takes exactly two operands (x WHILE c), got 3: add parentheses
task: t
tree: a WHILE b WHILE c
