# Regression (fixed): one robot, two alternatives of an OR on different resources. Its walk takes
# a and never b (§5 Starting: not an alternative of a leaf taken in this walk). The runtime used
# to start both and withdraw both, repeating the round 100–6000 times.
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
