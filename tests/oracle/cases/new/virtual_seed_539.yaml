# oracle_test virtual seed 539 (generator seed 539): makespan: runtime 7.25, oracle 7; behaviors of r1: runtime [b12 b5 b8 m0 m2 w7 ], oracle [b10 b11 b12 b5 b8 m0 m2 w7 ]; behaviors of r2: runtime [b10 b11 b3 b9 ], oracle [b3 b9 ]; rounds: runtime 22, oracle 23; 
# random scenario, seed 539
scenario: random_539
task:
  task: random_539
  tree: "(AND (AND b0 b1 (OR b2 b3) b4) (THEN b5 b6 w7 b8) (THEN b9 b10 b11 b12) (WHILE (WHILE (WHILE b13 m0) m1) m2))"
  behaviors:
    b0: {duration: 2, preconditions: ["i0"], effects: ["p0"], capabilities: [camera]}
    b1: {duration: 1.5, capabilities: [arm, camera]}
    b2: {duration: 1, preconditions: ["i0"], capabilities: [lift]}
    b3: {duration: 0.5, resources: [left_arm]}
    b4: {duration: 1, suitability: 0.5}
    b5: {duration: 1.5}
    b6: {duration: 1, resources: [left_arm], capabilities: [camera]}
    w7: {kind: condition, condition: i0}
    b8: {duration: 0.5, preconditions: ["i0"], capabilities: [arm]}
    b9: {duration: 1, capabilities: [lift]}
    b10: {duration: 2, effects: ["p1"], suitability: 2}
    b11: {duration: 0.5, effects: ["p2"], suitability: 2}
    b12: {duration: 0.5, effects: ["p3"]}
    b13: {duration: 3, capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 0.5, capabilities: [camera]}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm]}
    m2: {kind: maintain, condition: h2, duration: 1.5, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 2}
  - {id: r2, capabilities: [lift], speed: 0.5}
  - {id: r3}
  - {id: r4, capabilities: [arm, camera]}
  - {id: r5, capabilities: [camera, lift], speed: 0.5}
  - {id: r6, capabilities: [arm, lift], speed: 2}
  - {id: r7, capabilities: [camera, lift]}
  - {id: r8, capabilities: [arm, camera]}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 539
