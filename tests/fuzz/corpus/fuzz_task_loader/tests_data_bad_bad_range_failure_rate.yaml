# expect: bad_range_failure_rate.yaml:5:21: error: 'failure_rate' of behavior 'a' is 2: expected a number in [0, 1]
task: t
tree: a THEN b
behaviors:
  a: {failure_rate: 2}
