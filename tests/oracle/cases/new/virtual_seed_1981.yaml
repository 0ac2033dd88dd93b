# oracle_test virtual seed 1981 (generator seed 1981): behaviors of r1: runtime [b0 b2 b3 b6 m0 ], oracle [b0 b1 b3 b6 m0 ]; behaviors of r4: runtime [b0 b1 b7 ], oracle [b0 b7 ]; behaviors of r5: runtime [b0 ], oracle [b0 b2 ]; rounds: runtime 13, oracle 15; 
# random scenario, seed 1981
scenario: random_1981
task:
  task: random_1981
  tree: "(AND (AND b0 b1 (AND b2 b3) b4) (AND (WHILE b5 m0) b6 b7))"
  behaviors:
    b0: {duration: 1, effects: ["p0"], collaboration: joint, min_agents: 4, max_agents: 5}
    b1: {duration: 0.5, preconditions: ["i1", "!z2"], effects: ["p1"]}
    b2: {duration: 0.5, preconditions: ["i1"]}
    b3: {duration: 0.5, resources: [left_arm]}
    b4: {duration: 2, capabilities: [lift]}
    b5: {duration: 3, preconditions: ["i0"], effects: ["p2"], capabilities: [camera], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm], capabilities: [camera]}
    b6: {duration: 1, effects: ["p3"], capabilities: [lift], suitability: 3}
    b7: {duration: 1, resources: [left_arm, right_arm], collaboration: joint, min_agents: 3, max_agents: 3}
robots:
  - {id: r1, capabilities: [camera, lift], speed: 2}
  - {id: r2, capabilities: [camera, lift], position: [5, 5]}
  - {id: r3, capabilities: [camera, lift], position: [5, 2]}
  - {id: r4, capabilities: [arm, camera], position: [1, 4]}
  - {id: r5, capabilities: [arm, camera, lift], position: [1, 0], speed: 0.5}
  - {id: r6, capabilities: [arm, camera, lift], position: [5, 2], speed: 0.5}
  - {id: r7, capabilities: [arm, lift], position: [3, 0], speed: 0.5}
world:
  predicates: {h0: true, i0: true, i1: true}
  objects: {o0: [5, 5]}
clock: {kind: virtual}
seed: 1981
