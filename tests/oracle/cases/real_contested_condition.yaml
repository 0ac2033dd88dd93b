# Regression (fixed; real clock, was intermittent, about 1 run in 20): r2 finishes y and claims
# the condition behavior w (resource sensor); r1, still running x on body, contests it within the
# claim window (§5 Contesting: equal score, lower index) and r2 aborts. When door comes true at 3,
# w must succeed on r1 (§6 condition); the runtime's bad runs used to stall.
scenario: real_contested_condition
task:
  task: real_contested_condition
  tree: "x AND (y THEN w)"
  behaviors:
    x: {duration: 2}
    y: {duration: 1}
    w: {kind: condition, condition: door, resources: [sensor]}
robots:
  - {id: r1}
  - {id: r2}
world:
  predicates: {door: false}
events:
  - {at: 3, set: {door: true}}
clock: {kind: real, speed: 500}
seed: 1
