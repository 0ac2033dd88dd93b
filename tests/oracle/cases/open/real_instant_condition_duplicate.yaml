# Real clock: two idle robots decide together; r1 takes x and (on its free sensor) w, r2's place
# gives it w. w's condition already holds, so each copy succeeds at its start, before any claim
# can reach the other robot: a duplicate completion (§5 verdict, §9 duplicates must be 0).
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
