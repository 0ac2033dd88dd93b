# Regression (fixed): an inner WHILE's maintenance behavior is paused (the outer condition is
# lost) and its own condition is lost while it is paused: it reports lost (§6 maintain, also while
# paused), and once resumed restores it before x may run again (§3 WHILE).
scenario: paused_maintain_loss
task:
  task: paused_maintain_loss
  tree: "(x WHILE inner) WHILE outer"
  behaviors:
    x: {duration: 4}
    inner: {kind: maintain, condition: h_inner, duration: 1, resources: [left_arm]}
    outer: {kind: maintain, condition: h_outer, duration: 1, resources: [right_arm]}
robots:
  - {id: r1}
events:
  - {at: 3, set: {h_outer: false}}
  - {at: 3.5, set: {h_inner: false}}
clock: {kind: virtual}
seed: 1
