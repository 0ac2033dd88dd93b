# oracle_test dense seed 593 (generator seed 2000593): makespan: runtime 8, oracle 5; behaviors of r1: runtime [b2 b7 b8 b9 w10 w11 ], oracle [b2 b6 b7 b8 b9 w10 w11 ]; behaviors of r4: runtime [b6 b8 b9 ], oracle [b8 b9 ]; rounds: runtime 15, oracle 14; 
# random scenario, seed 2000593
scenario: random_2000593
task:
  task: random_2000593
  tree: "(THEN (OR (THEN b0 (WHILE b1 m0)) (OR b2 b3 b4)) (THEN (AND b5 (THEN b6 b7) b8 b9) (THEN w10 w11 b12) b13 (OR b14 w15)))"
  goals: {"0": {name: g0, collaboration: joint}, "0.1.1": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, preconditions: ["!z2"], collaboration: joint, min_agents: 3, max_agents: 4}
    b1: {duration: 2, effects: ["p0"], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 0.5, suitability: 0.5}
    b2: {duration: 0.5, resources: [left_arm, right_arm], suitability: 3}
    b3: {duration: 1.5, effects: ["p1"], resources: [right_arm]}
    b4: {duration: 0.5, collaboration: joint, min_agents: 4, max_agents: 4}
    b5: {duration: 1, collaboration: joint, min_agents: 3, max_agents: 3}
    b6: {duration: 3, effects: ["p2"], resources: [left_arm], capabilities: [arm]}
    b7: {duration: 3, preconditions: ["p2"], resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b8: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm], suitability: 3}
    b9: {duration: 1, resources: [right_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    w10: {kind: condition, condition: p2, resources: [sensor]}
    w11: {kind: condition, condition: p2, capabilities: [lift]}
    b12: {duration: 1, effects: ["p3"], collaboration: joint, min_agents: 3, max_agents: 4}
    b13: {duration: 0.5, preconditions: ["p2"], effects: ["p4"], collaboration: joint, min_agents: 2, max_agents: 3}
    b14: {duration: 0.5, preconditions: ["p2"], effects: ["p5"], resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    w15: {kind: condition, condition: p4, resources: [sensor], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [arm, camera, lift]}
  - {id: r2, capabilities: [lift], speed: 2}
  - {id: r3, speed: 0.5, suitability: {w15: 0.5}}
  - {id: r4, capabilities: [arm], speed: 0.5}
  - {id: r5, capabilities: [arm, camera, lift], speed: 0.5}
events:
  - {at: 5, set: {h0: false}}
clock: {kind: virtual}
seed: 2000593
