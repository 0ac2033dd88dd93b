# oracle_test virtual seed 1674 (generator seed 1674): makespan: runtime 7.5, oracle 8; behaviors of r1: runtime [b3 b5 m1 ], oracle [b3 b4 b5 m1 ]; behaviors of r2: runtime [b4 ], oracle []; 
# random scenario, seed 1674
scenario: random_1674
task:
  task: random_1674
  tree: "(OR (WHILE (OR b0 b1) m0) (WHILE (THEN (THEN b2 b3) b4 b5 b6) m1))"
  goals: {"0.1.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, suitability: 0.5}
    b1: {duration: 1, preconditions: ["i1", "u0"], effects: ["p1"], resources: [right_arm]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm], suitability: 0.5}
    b2: {duration: 1, preconditions: ["i1"], effects: ["p2"], resources: [right_arm], capabilities: [arm]}
    b3: {duration: 0.5, preconditions: ["i0"]}
    b4: {duration: 1}
    b5: {duration: 2, preconditions: ["i0"]}
    b6: {duration: 3, preconditions: ["i0"], effects: ["p3"], resources: [left_arm], capabilities: [camera], suitability: 0.5}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [lift]}
  - {id: r2, speed: 2}
  - {id: r3, capabilities: [arm]}
  - {id: r4, capabilities: [arm, camera, lift]}
  - {id: r5, capabilities: [camera, lift], speed: 0.5}
  - {id: r6, capabilities: [arm]}
world:
  predicates: {i0: true, i1: true}
clock: {kind: virtual}
seed: 1674
