# expect: bad_empty_tree.yaml:3:7: error: empty 'tree': expected at least one root
task: t
tree: []
