# Regression (fixed): two idle robots and two tied joint behaviors that each need both. Spreading
# (§5, 2) gives j1 two places, so both robots gather on j1 (0–1), then on j2 (1–2). The runtime
# used to send r1 to j1 and r2 to j2, each waiting for a second agent for ever.
scenario: joint_spread_deadlock
task:
  task: joint_spread_deadlock
  tree: "j1 AND j2"
  behaviors:
    j1: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2}
    j2: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2}
robots:
  - {id: r1}
  - {id: r2}
clock: {kind: virtual}
seed: 1
