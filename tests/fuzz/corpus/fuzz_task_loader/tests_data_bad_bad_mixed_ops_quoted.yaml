# expect: bad_mixed_ops_quoted.yaml:3:21: error: mixed AND and THEN at 3:21: add parentheses
task: t
tree: "(x OR y) AND z THEN w"
