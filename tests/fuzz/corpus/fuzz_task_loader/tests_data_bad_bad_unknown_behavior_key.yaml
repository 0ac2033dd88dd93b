# expect: bad_unknown_behavior_key.yaml:5:7: error: unknown key 'duraton' in behavior 'a': did you mean 'duration'?
task: t
tree: a THEN b
behaviors:
  a: {duraton: 2}
