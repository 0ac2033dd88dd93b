# expect: bad_unknown_goal_key.yaml:5:3: error: unknown key 'nmae' in node 0: did you mean 'name'?
task: t
tree:
  then: [a, b]
  nmae: x
