# oracle_test virtual seed 1346 (generator seed 1346): behaviors of r2: runtime [b10 b6 ], oracle [b6 ]; behaviors of r6: runtime [b1 b4 ], oracle [b1 b10 b4 ]; 
# random scenario, seed 1346
scenario: random_1346
task:
  task: random_1346
  tree: "(AND (AND b0 b1 (OR b1 b2 b3) b4) b5 (AND (AND b6 b7) b8 b9 (WHILE b10 m0)))"
  behaviors:
    b0: {duration: 1, preconditions: ["i0"], effects: ["p0"], resources: [right_arm], object: o0}
    b1: {duration: 0.5, resources: [body, left_arm], collaboration: joint, min_agents: 3, max_agents: 4}
    b2: {duration: 3, preconditions: ["e0"]}
    b3: {duration: 0.5, preconditions: ["!z0"], resources: [left_arm, right_arm], suitability: 2, object: o0}
    b4: {duration: 1.5, preconditions: ["i1"], resources: [body, left_arm], capabilities: [camera]}
    b5: {duration: 0.5, effects: ["p1"], capabilities: [arm], object: o0}
    b6: {duration: 2}
    b7: {duration: 1.5, suitability: 3, object: o0}
    b8: {duration: 0.5, effects: ["p2"]}
    b9: {duration: 3, suitability: 2, object: o0}
    b10: {duration: 0.5, collaboration: joint, min_agents: 4, max_agents: 4, object: o0}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, position: [1, 3]}
  - {id: r3, capabilities: [camera, lift], speed: 2}
  - {id: r4, capabilities: [arm, lift], position: [4, 1]}
  - {id: r5, capabilities: [arm], position: [6, 1], speed: 2}
  - {id: r6, capabilities: [arm, camera, lift], position: [3, 2], speed: 2}
  - {id: r7, capabilities: [arm, camera, lift], position: [6, 0]}
world:
  predicates: {e0: false, i0: true, i1: true}
  objects: {o0: [2, 2]}
events:
  - {at: 2.5, set: {e0: true}}
clock: {kind: virtual}
seed: 1346
