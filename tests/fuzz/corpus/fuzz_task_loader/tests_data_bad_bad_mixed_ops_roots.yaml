# expect: bad_mixed_ops_roots.yaml:5:13: error: mixed WHILE and THEN at 5:13: add parentheses
task: t
tree:
  - a THEN b
  - x WHILE hold THEN y
