# expect: bad_missing_tree.yaml:2:1: error: missing 'tree'
task: t
behaviors: {a: {duration: 1}}
