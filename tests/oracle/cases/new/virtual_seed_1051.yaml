# oracle_test virtual seed 1051 (generator seed 1051): behaviors of r1: runtime [b1 b1 b2 b3 b4 m0 ], oracle [b1 b2 b3 b4 m0 ]; behaviors of r2: runtime [b8 ], oracle [b1 b8 ]; rounds: runtime 22, oracle 23; 
# random scenario, seed 1051
scenario: random_1051
task:
  task: random_1051
  tree: "(WHILE (AND (WHILE (THEN b0 (AND b1 b2 b3)) m0) (THEN b4 b5 b6 (OR b1 b7)) b8) m1)"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.0.0.1": {name: g1, collaboration: exclusive}, "0.0.1.3": {name: g2, collaboration: joint}}
  behaviors:
    b0: {duration: 3, effects: ["p0"], resources: [body, right_arm], object: o0}
    b1: {duration: 0.5, suitability: 2}
    b2: {duration: 1, effects: ["p1"], resources: [body, right_arm], object: o2}
    b3: {duration: 1.5}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
    b4: {duration: 0.5, suitability: 3, failure_rate: 0.4, max_retries: 1}
    b5: {duration: 0.5, effects: ["p2"], resources: [left_arm, right_arm], object: o1, failure_rate: 0.2, max_retries: 1}
    b6: {duration: 3, resources: [left_arm], object: o1}
    b7: {duration: 1.5, resources: [body, left_arm], object: o0}
    b8: {duration: 2}
    m1: {kind: maintain, condition: h1, duration: 1, capabilities: [arm]}
robots:
  - {id: r1, position: [1, 5]}
  - {id: r2, capabilities: [lift], position: [2, 4], speed: 2}
  - {id: r3, capabilities: [arm, camera], position: [5, 6], speed: 0.5}
  - {id: r4, capabilities: [camera, lift]}
  - {id: r5, capabilities: [arm, lift], suitability: {m1: 2}}
  - {id: r6, capabilities: [arm, camera, lift]}
world:
  predicates: {e0: false, e1: false, i0: true}
  objects: {o0: [6, 5], o1: [2, 3], o2: [3, 2]}
events:
  - {at: 0.5, set: {e0: true}}
  - {at: 2.5, set: {e1: true}}
clock: {kind: virtual}
seed: 1051
