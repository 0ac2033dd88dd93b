# A joint behavior fails for good while two robots are engaged: the teammate's copy must stop
# and drop its claim (§4 FAILED adopted; INACTIVE when a copy stops being ACTIVE) so that the OR
# turns to walk. The runtime keeps r2's copy engaged (body busy) and stalls.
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
