# oracle_test virtual seed 283 (generator seed 283): behaviors of r1: runtime [b3 b5 b7 ], oracle [b2 b3 b5 ]; behaviors of r2: runtime [b0 b0 b1 b6 ], oracle [b0 b0 b1 b7 ]; behaviors of r3: runtime [b1 b8 ], oracle [b1 b6 ]; behaviors of r4: runtime [b1 ], oracle [b1 b8 ]; behaviors of r6: runtime [b1 b2 m0 ], oracle [b1 m0 ]; rounds: runtime 16, oracle 15; 
# random scenario, seed 283
scenario: random_283
task:
  task: random_283
  tree: "(WHILE (AND (THEN b0 b1 b2) (THEN (THEN b3 (OR b4 b5) b0) (AND b6 b7 b8))) m0)"
  behaviors:
    b0: {duration: 2, effects: ["p0"], capabilities: [arm]}
    b1: {duration: 3, preconditions: ["p0"], effects: ["p1"], collaboration: joint, min_agents: 4, max_agents: 4, suitability: 3}
    b2: {duration: 3, preconditions: ["p0"], effects: ["p2"]}
    b3: {duration: 1.5, effects: ["p3"]}
    b4: {duration: 1, effects: ["p4"], capabilities: [arm]}
    b5: {duration: 2, preconditions: ["p3"], effects: ["p5"], resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b6: {duration: 1, effects: ["p6"]}
    b7: {duration: 2, preconditions: ["p0"], effects: ["p7"]}
    b8: {duration: 1, effects: ["p8"], resources: [body, left_arm]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [lift, arm]}
robots:
  - {id: r1}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [camera]}
  - {id: r4, capabilities: [camera], speed: 0.5}
  - {id: r5, suitability: {b5: 2}}
  - {id: r6, capabilities: [arm, lift]}
clock: {kind: virtual}
seed: 283
