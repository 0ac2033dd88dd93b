# Regression (fixed): a joint behavior fails for good while two robots are engaged; the
# teammate's copy stops and drops its claim (§4 FAILED adopted; §6 a teammate's copy of a FAILED
# behavior stops) and the OR turns to walk. The runtime used to keep r2's copy engaged and stall.
scenario: joint_fail_or
task:
  task: joint_fail_or
  tree: "carry OR walk"
  behaviors:
    carry: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2, failure_rate: 1, max_retries: 0}
    walk: {duration: 3}
robots:
  - {id: r1}
  - {id: r2}
clock: {kind: virtual}
seed: 1
