# oracle_test virtual seed 28 (generator seed 28): behaviors of r1: runtime [b0 b1 b15 b16 b2 b3 b4 b5 b7 ], oracle [b0 b1 b15 b16 b2 b3 b4 b5 b7 w9 ]; behaviors of r2: runtime [b2 b3 b8 w9 ], oracle [b2 b3 b8 ]; 
# random scenario, seed 28
scenario: random_28
task:
  task: random_28
  tree: "(AND (THEN (THEN b0 b1 b2 b3) (THEN b4 (AND b5 b6) b7)) (THEN b8 (OR w9 b10) b11) (WHILE (OR b12 b13 b14 b15) b16))"
  behaviors:
    b0: {duration: 3, effects: ["p0"], resources: [left_arm]}
    b1: {duration: 2, capabilities: [arm], suitability: 3}
    b2: {duration: 1, effects: ["p1"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    b3: {duration: 3, effects: ["p2"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 0.5}
    b4: {duration: 1.5, preconditions: ["p1"], effects: ["p3"], resources: [body, right_arm], capabilities: [camera], suitability: 3}
    b5: {duration: 3, preconditions: ["p0"]}
    b6: {duration: 2, capabilities: [lift]}
    b7: {duration: 1, effects: ["p4"], resources: [left_arm]}
    b8: {duration: 2, preconditions: ["i0"], effects: ["p5"], capabilities: [camera]}
    w9: {kind: condition, condition: i0, resources: [sensor], capabilities: [camera], suitability: 2}
    b10: {duration: 2, preconditions: ["i0"], resources: [body, right_arm]}
    b11: {duration: 1.5, preconditions: ["p5"], capabilities: [arm]}
    b12: {duration: 1.5, collaboration: joint, min_agents: 3, max_agents: 4, capabilities: [camera]}
    b13: {duration: 3, effects: ["p6"], capabilities: [camera]}
    b14: {duration: 1.5, preconditions: ["i0"], effects: ["p7"]}
    b15: {duration: 1.5, resources: [body, right_arm], suitability: 2}
    b16: {duration: 1.5, effects: ["p8"], suitability: 2}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 2}
  - {id: r2, capabilities: [camera]}
  - {id: r3, capabilities: [arm]}
  - {id: r4, capabilities: [camera, lift]}
  - {id: r5, capabilities: [camera, lift], speed: 0.5}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 28
