# Regression (fixed; real clock): two idle robots decide together; r1 takes x and (on its free
# sensor) w, r2's place gives it w. w's condition already holds: each copy would succeed at its
# start; §5 Early success makes them wait the claim window out, so no duplicate (§9).
scenario: real_instant_condition_duplicate
task:
  task: real_instant_condition_duplicate
  tree: "x AND w"
  behaviors:
    x: {duration: 1}
    w: {kind: condition, condition: door, resources: [sensor]}
robots:
  - {id: r1}
  - {id: r2}
world:
  predicates: {door: true}
clock: {kind: real, speed: 500}
seed: 1
