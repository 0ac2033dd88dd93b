# oracle_test virtual seed 1270 (generator seed 1270): behaviors of r2: runtime [b4 b5 b6 b7 m2 w9 ], oracle [b4 b5 b6 b7 m2 ]; behaviors of r5: runtime [b0 b1 b8 ], oracle [b0 b1 b8 w9 ]; rounds: runtime 20, oracle 22; 
# random scenario, seed 1270
scenario: random_1270
task:
  task: random_1270
  tree: "(AND (THEN (WHILE b0 m0) (OR (AND b1 b2 w3) b1)) (WHILE b4 m1) (THEN (THEN b5 b6) b7 b8 w9) (WHILE (WHILE b10 m2) m3))"
  behaviors:
    b0: {duration: 3, preconditions: ["i1"]}
    m0: {kind: maintain, condition: h0, duration: 2, suitability: 0.5}
    b1: {duration: 1.5, resources: [right_arm], suitability: 2}
    b2: {duration: 2, effects: ["p0"], suitability: 0.5}
    w3: {kind: condition, condition: i1, suitability: 3}
    b4: {duration: 0.5, capabilities: [camera]}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [left_arm]}
    b5: {duration: 1, preconditions: ["i1"], effects: ["p1"], resources: [body, right_arm], capabilities: [camera]}
    b6: {duration: 0.5, preconditions: ["i1"]}
    b7: {duration: 2, effects: ["p2"], capabilities: [camera]}
    b8: {duration: 0.5, effects: ["p3"]}
    w9: {kind: condition, condition: i1, resources: [sensor]}
    b10: {duration: 3, effects: ["p4"]}
    m2: {kind: maintain, condition: h2, duration: 0.5, resources: [left_arm]}
    m3: {kind: maintain, condition: h3, duration: 2}
robots:
  - {id: r1, capabilities: [arm], speed: 0.5}
  - {id: r2, capabilities: [camera], speed: 0.5}
  - {id: r3}
  - {id: r4, capabilities: [camera], speed: 0.5}
  - {id: r5, capabilities: [camera, lift]}
world:
  predicates: {h2: true, i0: true, i1: true}
events:
  - {at: 2.5, set: {h2: true}}
  - {at: 3, set: {h0: false}}
  - {at: 5, set: {h1: false}}
clock: {kind: virtual}
seed: 1270
