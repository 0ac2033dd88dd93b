# expect: bad_dup_goal_nested.yaml:6:7: error: duplicate goal name 'step'
task: t
tree:
  and:
    - {then: [a, b], name: step}
    - then: [c, d]
      name: step
