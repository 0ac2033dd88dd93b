# oracle_test virtual seed 1706 (generator seed 1706): behaviors of r1: runtime [b0 b13 b5 b6 b7 ], oracle [b0 b13 b2 b5 b6 b7 ]; behaviors of r2: runtime [b1 b12 b2 b4 ], oracle [b1 b12 b4 ]; rounds: runtime 17, oracle 16; 
# random scenario, seed 1706
scenario: random_1706
task:
  task: random_1706
  tree:
    - "(AND b0 (THEN b1 b2) (AND b3 b4))"
    - "(AND (THEN b5 b6 (OR b7 b8)) (OR b9 b10 b11) b12 b13)"
  behaviors:
    b0: {duration: 0.5, resources: [right_arm]}
    b1: {duration: 1, effects: ["p0"], resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm]}
    b2: {duration: 2, preconditions: ["p0"]}
    b3: {duration: 3}
    b4: {duration: 1.5, capabilities: [lift], suitability: 2}
    b5: {duration: 3, resources: [left_arm]}
    b6: {duration: 1.5}
    b7: {duration: 3, suitability: 3}
    b8: {duration: 3, effects: ["p1"], resources: [left_arm, right_arm]}
    b9: {duration: 2, resources: [body, left_arm]}
    b10: {duration: 1.5, resources: [body, right_arm], suitability: 2}
    b11: {duration: 1, capabilities: [arm]}
    b12: {duration: 1, effects: ["p2"], capabilities: [lift]}
    b13: {duration: 1, suitability: 2}
robots:
  - {id: r1, speed: 0.5}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3, capabilities: [camera]}
  - {id: r4, capabilities: [arm], speed: 2}
  - {id: r5, capabilities: [lift], speed: 0.5}
clock: {kind: virtual}
seed: 1706
