# oracle_test virtual seed 1767 (generator seed 1767): behaviors of r1: runtime [m0 m1 w0 ], oracle [b3 m0 m1 w0 ]; behaviors of r3: runtime [b1 b3 m4 ], oracle [b1 m4 ]; rounds: runtime 19, oracle 23; 
# random scenario, seed 1767
scenario: random_1767
task:
  task: random_1767
  tree: "(AND w0 (THEN (WHILE b1 m0) (WHILE b2 m1) b3) (WHILE (WHILE (WHILE b4 m2) m3) m4) (AND b5 b6))"
  behaviors:
    w0: {kind: condition, condition: e0}
    b1: {duration: 1.5, capabilities: [camera]}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm]}
    b2: {duration: 1, preconditions: ["e0"], resources: [left_arm]}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [left_arm]}
    b3: {duration: 1.5, preconditions: ["e1"], effects: ["p0"], suitability: 3}
    b4: {duration: 3, preconditions: ["e0"]}
    m2: {kind: maintain, condition: h2, duration: 0.5, resources: [left_arm]}
    m3: {kind: maintain, condition: h3, duration: 0.5, resources: [left_arm], capabilities: [camera, lift]}
    m4: {kind: maintain, condition: h4, duration: 3, resources: [left_arm], capabilities: [lift]}
    b5: {duration: 1, resources: [body, right_arm]}
    b6: {duration: 2, preconditions: ["!z0"], resources: [left_arm, right_arm], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [camera, lift]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [camera, lift], speed: 2}
  - {id: r4, capabilities: [camera], speed: 0.5}
  - {id: r5, capabilities: [arm], speed: 2}
  - {id: r6, capabilities: [arm, camera, lift]}
world:
  predicates: {e0: false, e1: false, h0: true, i0: true}
events:
  - {at: 2, set: {e0: true}}
  - {at: 2, set: {h0: false}}
  - {at: 2, set: {h3: false}}
  - {at: 3, set: {e1: true}}
  - {at: 6, set: {h2: false}}
clock: {kind: virtual}
seed: 1767
