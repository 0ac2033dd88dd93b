# expect: bad_empty_goal.yaml:5:7: error: empty goal: AND node 0.0 has no children
task: t
tree:
  then:
    - and: []
    - a
