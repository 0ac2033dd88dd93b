# expect: bad_type_duration.yaml:5:17: error: expected a number for 'duration' of behavior 'a'
task: t
tree: a THEN b
behaviors:
  a: {duration: abc}
