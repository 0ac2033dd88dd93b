# expect: bad_goal_named_twice.yaml:6:9: error: goal 0 is named twice
task: t
tree:
  then: [a, b]
  name: first
goals: {"0": second}
