# expect: bad_goal_behavior_name.yaml:4:9: error: goal name 'a' of node 0 is also a behavior's name
task: t
tree: a THEN b
goals: {"0": a}
