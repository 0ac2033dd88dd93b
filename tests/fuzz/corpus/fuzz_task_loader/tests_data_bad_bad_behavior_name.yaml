# expect: bad_behavior_name.yaml:5:3: error: '9lives' is not a behavior name
task: t
tree: a THEN b
behaviors:
  9lives: {duration: 2}
