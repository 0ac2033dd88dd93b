# expect: bad_range_duration.yaml:6:15: error: 'duration' of behavior 'a' is -1: expected a number in [0, inf]
task: t
tree: a THEN b
behaviors:
  a:
    duration: -1
