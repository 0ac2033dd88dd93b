# oracle_test virtual seed 1049 (generator seed 1049): behaviors of r1: runtime [b0 b11 b12 b16 b3 b4 b5 b7 b8 ], oracle [b0 b1 b11 b12 b16 b2 b3 b4 b7 b8 ]; behaviors of r2: runtime [b0 b1 b10 b15 b2 b2 b4 b6 b7 w9 ], oracle [b0 b10 b15 b2 b4 b5 b6 b7 w9 ]; rounds: runtime 35, oracle 33; 
# random scenario, seed 1049
scenario: random_1049
task:
  task: random_1049
  tree:
    - "(THEN (AND (AND b0 b1 b2 b3) (THEN b4 b5) b6 (THEN b7 b8)) (WHILE (AND (THEN w9 b2 b10 b11) (THEN b12 (WHILE b13 m0) b14)) m1))"
    - "(THEN b15 b16)"
  goals: {"0.0.0": {name: g0, collaboration: joint}, "0.0.3": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 2}
    b1: {duration: 3, effects: ["p0"]}
    b2: {duration: 0.5, effects: ["p1"]}
    b3: {duration: 1.5, resources: [body, left_arm]}
    b4: {duration: 0.5, collaboration: joint, min_agents: 2, max_agents: 2}
    b5: {duration: 3}
    b6: {duration: 1.5}
    b7: {duration: 1.5, collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5}
    b8: {duration: 2, effects: ["p2"]}
    w9: {kind: condition, condition: p2}
    b10: {duration: 1}
    b11: {duration: 1, preconditions: ["p2"]}
    b12: {duration: 0.5, effects: ["p3"], resources: [body, left_arm], suitability: 2}
    b13: {duration: 2, effects: ["p4"], resources: [body, left_arm], suitability: 0.5}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
    b14: {duration: 0.5, effects: ["p5"], capabilities: [arm]}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [left_arm]}
    b15: {duration: 0.5, suitability: 0.5}
    b16: {duration: 3, effects: ["p6", "!h1"], resources: [body, left_arm], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [arm, camera]}
  - {id: r2}
events:
  - {at: 6, set: {h0: false}}
clock: {kind: virtual}
seed: 1049
