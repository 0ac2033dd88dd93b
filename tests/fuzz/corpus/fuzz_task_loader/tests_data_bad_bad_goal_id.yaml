# expect: bad_goal_id.yaml:4:9: error: goal id '0.0' names no goal node of the tree: did you mean '0'?
task: t
tree: a THEN b
goals: {"0.0": x}
