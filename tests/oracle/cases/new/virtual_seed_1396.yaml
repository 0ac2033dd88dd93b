# oracle_test virtual seed 1396 (generator seed 1396): behaviors of r5: runtime [], oracle [b8 ]; behaviors of r6: runtime [b6 b8 ], oracle [b6 ]; rounds: runtime 21, oracle 22; 
# random scenario, seed 1396
scenario: random_1396
task:
  task: random_1396
  tree: "(AND (THEN (THEN (WHILE w0 m0) b1 b2) (THEN b3 b4 b5)) (THEN b6 (THEN b7 b8) (WHILE b6 m1)) (WHILE (OR b9 w10 b11 b12) m2))"
  goals: {"0.0.0.0": {name: g0, collaboration: joint}, "0.0.1": {name: g1, collaboration: exclusive}, "0.1.2": {name: g2, collaboration: exclusive}}
  behaviors:
    w0: {kind: condition, condition: e0}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm]}
    b1: {duration: 2, effects: ["p0"]}
    b2: {duration: 2, preconditions: ["i0"], suitability: 0.5}
    b3: {duration: 1, preconditions: ["!z1"], suitability: 3}
    b4: {duration: 1.5, resources: [left_arm], capabilities: [lift], object: o0}
    b5: {duration: 2, preconditions: ["i0"], effects: ["p1"], resources: [right_arm], capabilities: [camera], object: o0}
    b6: {duration: 0.5, resources: [body, left_arm], capabilities: [lift], suitability: 0.5, object: o0}
    b7: {duration: 1.5, effects: ["h0"], resources: [body, left_arm], object: o0}
    b8: {duration: 2, effects: ["p2", "!h0"], resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm], capabilities: [camera]}
    b9: {duration: 1.5, preconditions: ["i0", "!z0"], capabilities: [camera, arm], object: o0}
    w10: {kind: condition, condition: e0, resources: [sensor], capabilities: [camera], object: o0}
    b11: {duration: 1.5, preconditions: ["e0"], resources: [left_arm, right_arm], object: o0}
    b12: {duration: 1.5, preconditions: ["e0"]}
    m2: {kind: maintain, condition: h2, duration: 1.5, resources: [right_arm], suitability: 3}
robots:
  - {id: r1, capabilities: [camera], position: [0, 6]}
  - {id: r2, capabilities: [camera], position: [4, 2], speed: 2, suitability: {b3: 0.5}}
  - {id: r3, capabilities: [arm, lift], position: [2, 4], speed: 2}
  - {id: r4, capabilities: [arm, camera], suitability: {b2: 0.5}}
  - {id: r5, position: [5, 1], speed: 2}
  - {id: r6, capabilities: [lift]}
world:
  predicates: {e0: false, i0: true}
  objects: {o0: [4, 3]}
events:
  - {at: 2.5, set: {e0: true}}
  - {at: 4, set: {h2: false}}
  - {at: 6, set: {h1: false}}
clock: {kind: virtual}
seed: 1396
