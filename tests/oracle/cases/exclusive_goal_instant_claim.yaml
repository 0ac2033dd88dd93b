# Regression (the oracle was wrong; random seed 2572 of an earlier generator): r3 starts the
# instant condition w0, the first child of the exclusive goal g0 (0.0), and w0 ends in the same
# act. g0 became ACTIVE on r3 at that start and stays so, claimed (§2), so r2's start of b1 (0.0.1)
# (chosen in the same round) is refused and r3 does b1 itself. The oracle only looked at states
# between acts, never saw g0 ACTIVE on r3, and let r2 into g0. Oracle fixed (QUESTIONS.md Q18).
# Both: done, makespan 4.
scenario: random_2572
task:
  task: random_2572
  tree: "(AND (AND w0 b1) (AND b1 b2) (OR (AND w3 b4) b5 b6) b7)"
  goals: {"0.0": {name: g0, collaboration: exclusive}}
  behaviors:
    w0: {kind: condition, condition: i0, capabilities: [camera], suitability: 3, object: o1}
    b1: {duration: 1.5, effects: ["p0"]}
    b2: {duration: 0.5, resources: [left_arm], capabilities: [lift], object: o1}
    w3: {kind: condition, condition: i0, capabilities: [lift, arm], object: o1}
    b4: {duration: 2}
    b5: {duration: 2, object: o0}
    b6: {duration: 2, capabilities: [lift], object: o1}
    b7: {duration: 0.5, preconditions: ["!z1"], suitability: 3, failure_rate: 0.2, max_retries: 1}
robots:
  - {id: r1, capabilities: [arm, lift], position: [5, 0]}
  - {id: r2, capabilities: [arm, camera, lift], position: [1, 3]}
  - {id: r3, capabilities: [camera, lift], speed: 2, suitability: {b7: 0.5}}
  - {id: r4, capabilities: [camera, lift], position: [1, 3], speed: 0.5}
world:
  predicates: {i0: true}
  objects: {o0: [3, 3], o1: [4, 1]}
clock: {kind: virtual}
seed: 2572
