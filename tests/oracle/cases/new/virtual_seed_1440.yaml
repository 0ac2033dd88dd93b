# oracle_test virtual seed 1440 (generator seed 1440): outcome: runtime done, oracle stalled; behaviors of r1: runtime [b0 b0 b2 b6 b7 w1 ], oracle [b0 b6 ]; behaviors of r2: runtime [b3 m0 m1 ], oracle [b0 b3 m1 w1 ]; behaviors of r3: runtime [b8 ], oracle [b7 b8 ]; rounds: runtime 19, oracle 18; 
# random scenario, seed 1440
scenario: random_1440
task:
  task: random_1440
  tree: "(AND (WHILE (AND b0 w1 b2) m0) (WHILE b3 m1) (AND (AND b0 w4) b5 (THEN b6 b7)) (OR b8 b9 (OR b10 b11)))"
  goals: {"0.0.0": {name: g0, collaboration: exclusive}, "0.3.2": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, resources: [left_arm, right_arm]}
    w1: {kind: condition, condition: i1, resources: [sensor]}
    b2: {duration: 0.5, preconditions: ["i1"], effects: ["p0"]}
    m0: {kind: maintain, condition: h0, duration: 3}
    b3: {duration: 0.5, preconditions: ["!z1"], effects: ["p1"], resources: [right_arm]}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm], suitability: 0.5}
    w4: {kind: condition, condition: i1}
    b5: {duration: 1, resources: [body, left_arm]}
    b6: {duration: 3}
    b7: {duration: 3}
    b8: {duration: 1.5, effects: ["p2", "!h1"]}
    b9: {duration: 3, effects: ["p3", "!h0"]}
    b10: {duration: 2, effects: ["p4"], resources: [body, left_arm], capabilities: [arm, lift]}
    b11: {duration: 2, effects: ["p5", "!h0"]}
robots:
  - {id: r1, speed: 0.5}
  - {id: r2, capabilities: [arm], speed: 0.5}
  - {id: r3, capabilities: [arm, camera]}
  - {id: r4, capabilities: [arm, camera, lift], suitability: {b11: 0.5}}
  - {id: r5, capabilities: [arm], speed: 2}
  - {id: r6, capabilities: [camera, lift]}
  - {id: r7, capabilities: [arm], speed: 2}
world:
  predicates: {i0: true, i1: true}
events:
  - {at: 2, set: {h1: false}}
  - {at: 8, set: {h0: false}}
clock: {kind: virtual}
seed: 1440
