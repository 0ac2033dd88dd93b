# expect: bad_joint_min_max.yaml:5:3: error: joint behavior 'carry' has min_agents 3 > max_agents 2
task: t
tree: a THEN carry
behaviors:
  carry: {collaboration: joint, min_agents: 3, max_agents: 2}
