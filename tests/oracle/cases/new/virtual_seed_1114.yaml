# oracle_test virtual seed 1114 (generator seed 1114): behaviors of r1: runtime [b6 b7 b8 b9 m1 ], oracle [b4 b5 b6 b8 m1 ]; behaviors of r3: runtime [b2 b4 b5 b8 ], oracle [b2 b7 b8 b9 ]; rounds: runtime 20, oracle 21; 
# random scenario, seed 1114
scenario: random_1114
task:
  task: random_1114
  tree: "(WHILE (AND (AND (OR b0 b1) (WHILE b2 m0)) (THEN b3 b4 b5 b6) b7 (AND b8 b9)) m1)"
  behaviors:
    b0: {duration: 1, effects: ["p0"], resources: [left_arm]}
    b1: {duration: 3, resources: [body, left_arm], suitability: 3}
    b2: {duration: 0.5, effects: ["p1"], capabilities: [lift], suitability: 3}
    m0: {kind: maintain, condition: h0, duration: 1}
    b3: {duration: 1.5, resources: [right_arm], suitability: 0.5}
    b4: {duration: 1, effects: ["p2", "!h0"], capabilities: [camera]}
    b5: {duration: 3}
    b6: {duration: 2, preconditions: ["p2"], effects: ["p3"]}
    b7: {duration: 0.5, effects: ["p4"]}
    b8: {duration: 1.5, collaboration: joint, min_agents: 3, max_agents: 3}
    b9: {duration: 0.5, effects: ["p5"], capabilities: [arm]}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm], suitability: 2}
robots:
  - {id: r1, capabilities: [arm, camera]}
  - {id: r2, capabilities: [lift], speed: 2}
  - {id: r3, capabilities: [arm, camera, lift]}
events:
  - {at: 2, set: {h1: false}}
clock: {kind: virtual}
seed: 1114
