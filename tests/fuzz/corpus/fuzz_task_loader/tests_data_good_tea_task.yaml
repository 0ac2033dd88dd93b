# The task of DESIGN.md section 1, with richer defaults.
task: tea_and_sandwich
description: cup, sugar and tea; bread, filling, bread
tree: "(cup THEN (sugar AND tea)) AND (left_bread THEN (meat OR lettuce) THEN right_bread)"
goals: {"0": serve, "0.0": make_tea}
defaults: {duration: 2, max_retries: 5}
behaviors:
  cup:   {duration: 4, effects: [cup_on_table], capabilities: [arm], object: cup}
  sugar: {duration: 2, preconditions: [cup_on_table, "!sugar_spilt"]}
  carry: {duration: 6, collaboration: joint, min_agents: 2, max_agents: 3}
  hold:  {kind: maintain, condition: cup_held}
  meat:
    duration: 3
    suitability: 0.5
    failure_rate: 0.25
    resources: [gripper]
    description: the slow one
  lettuce:
