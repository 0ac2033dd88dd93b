# oracle_test virtual seed 1470 (generator seed 1470): behaviors of r1: runtime [b2 m1 ], oracle [m1 ]; behaviors of r2: runtime [b0 ], oracle [b0 b2 ]; 
# random scenario, seed 1470
scenario: random_1470
task:
  task: random_1470
  tree: "(WHILE (THEN b0 (WHILE b1 m0) b2) m1)"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2}
    b1: {duration: 1, capabilities: [arm, lift], suitability: 0.5, object: o0}
    m0: {kind: maintain, condition: h0, duration: 1.5, suitability: 2, object: o0}
    b2: {duration: 3, effects: ["!h0"], resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm], object: o0}
robots:
  - {id: r1, speed: 0.5}
  - {id: r2, position: [0, 2], speed: 0.5}
  - {id: r3, capabilities: [arm], position: [5, 5]}
  - {id: r4, capabilities: [camera, lift], position: [3, 0], speed: 0.5}
  - {id: r5, capabilities: [lift], position: [2, 3]}
  - {id: r6, capabilities: [camera], position: [6, 4], speed: 0.5}
  - {id: r7, capabilities: [arm, camera, lift], position: [4, 4]}
  - {id: r8}
world:
  predicates: {h0: true, i0: true}
  objects: {o0: [6, 4]}
events:
  - {at: 1.5, set: {h1: true}}
clock: {kind: virtual}
seed: 1470
