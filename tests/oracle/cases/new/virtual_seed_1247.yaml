# oracle_test virtual seed 1247 (generator seed 1247): behaviors of r1: runtime [b4 b7 m0 m1 ], oracle [b10 b11 b4 b7 b9 m0 m1 ]; behaviors of r2: runtime [b0 b0 b10 b11 b8 b9 w1 ], oracle [b0 b0 b5 b8 w1 ]; behaviors of r3: runtime [b3 b5 ], oracle [b3 ]; rounds: runtime 25, oracle 24; 
# random scenario, seed 1247
scenario: random_1247
task:
  task: random_1247
  tree: "(THEN (WHILE (AND (THEN (THEN b0 w1) b0) (OR b2 b3)) m0) (AND (THEN b4 (WHILE b5 m1) (OR b6 b7)) (THEN b8 b9 b10 b11)))"
  behaviors:
    b0: {duration: 1.5}
    w1: {kind: condition, condition: e1}
    b2: {duration: 3, preconditions: ["e0"]}
    b3: {duration: 1, effects: ["p0"]}
    m0: {kind: maintain, condition: h0, duration: 1}
    b4: {duration: 0.5, preconditions: ["e1"], effects: ["p1"], suitability: 2}
    b5: {duration: 1.5, effects: ["p2"], resources: [body, left_arm]}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [left_arm]}
    b6: {duration: 3}
    b7: {duration: 0.5, capabilities: [lift]}
    b8: {duration: 1, preconditions: ["e0"]}
    b9: {duration: 1, preconditions: ["i1"], effects: ["p3", "h0"], capabilities: [lift]}
    b10: {duration: 0.5, preconditions: ["h0"], effects: ["p4"]}
    b11: {duration: 1, effects: ["!h1"], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [camera, lift]}
  - {id: r2, capabilities: [arm, camera, lift]}
  - {id: r3, capabilities: [arm]}
  - {id: r4, capabilities: [arm, lift]}
  - {id: r5, capabilities: [camera, lift]}
  - {id: r6, capabilities: [camera], speed: 2}
  - {id: r7}
  - {id: r8, capabilities: [camera], speed: 2}
world:
  predicates: {e0: false, e1: false, h0: true, i0: true, i1: true}
events:
  - {at: 0.5, set: {e0: true}}
  - {at: 1, set: {e1: true}}
  - {at: 5, set: {h1: false}}
clock: {kind: virtual}
seed: 1247
