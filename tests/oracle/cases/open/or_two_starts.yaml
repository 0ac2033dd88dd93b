# One robot, two alternatives of an OR on different resources: its act starts both (§5 Starting).
# The OR must keep the first in child order (§3 OR) and abort the other; the runtime withdraws
# both, and the round repeats a varying number of times (100–6000 rounds at t=0 seen).
scenario: or_two_starts
task:
  task: or_two_starts
  tree: "a OR b"
  behaviors:
    a: {duration: 1}
    b: {duration: 1, resources: [left_arm]}
robots:
  - {id: r1}
clock: {kind: virtual}
seed: 1
