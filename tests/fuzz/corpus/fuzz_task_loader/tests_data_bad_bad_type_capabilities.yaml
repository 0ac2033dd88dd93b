# expect: bad_type_capabilities.yaml:5:21: error: expected a list of names for 'capabilities' of behavior 'a'
task: t
tree: a THEN b
behaviors:
  a: {capabilities: {arm: yes}}
