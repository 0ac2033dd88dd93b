# oracle_test virtual seed 339 (generator seed 339): behaviors of r1: runtime [b0 ], oracle [b0 b1 ]; behaviors of r3: runtime [b1 ], oracle []; 
# random scenario, seed 339
scenario: random_339
task:
  task: random_339
  tree: "(AND (THEN b0 b1 b2) (WHILE (WHILE b2 m0) m1))"
  goals: {"0.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2, preconditions: ["!z2"], capabilities: [arm]}
    b1: {duration: 0.5, effects: ["p0"]}
    b2: {duration: 0.5, resources: [body, right_arm], capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 3}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [arm, camera], position: [5, 5], speed: 2, suitability: {m1: 0.5}}
  - {id: r2, capabilities: [arm, lift], position: [1, 3]}
  - {id: r3, capabilities: [arm, camera], position: [6, 4], speed: 0.5}
world:
  predicates: {e0: false, h1: true}
  objects: {o0: [1, 5]}
events:
  - {at: 3, set: {h0: false}}
  - {at: 3, set: {h1: false}}
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 339
