# expect: bad_mixed_ops.yaml:3:14: error: mixed THEN and OR at 3:14: add parentheses
task: t
tree: a THEN b OR c
