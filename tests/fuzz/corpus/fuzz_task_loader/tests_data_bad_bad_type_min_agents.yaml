# expect: bad_type_min_agents.yaml:5:41: error: expected a whole number for 'min_agents' of behavior 'a'
task: t
tree: a THEN b
behaviors:
  a: {collaboration: joint, min_agents: 1.5}
