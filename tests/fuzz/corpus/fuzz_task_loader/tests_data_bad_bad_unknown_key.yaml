# expect: bad_unknown_key.yaml:4:1: error: unknown key 'behaviours' in the task: did you mean 'behaviors'?
task: t
tree: a THEN b
behaviours:
  a: {duration: 2}
