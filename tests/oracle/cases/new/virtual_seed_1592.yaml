# oracle_test virtual seed 1592 (generator seed 1592): makespan: runtime 32.5, oracle 34; behaviors of r2: runtime [b0 b4 b5 m1 ], oracle [b4 b5 ]; behaviors of r3: runtime [b12 b2 b2 b3 m0 ], oracle [b0 b2 b3 m0 m1 ]; behaviors of r4: runtime [b0 b10 ], oracle [b0 b2 b9 ]; behaviors of r5: runtime [b1 b9 ], oracle [b1 b10 ]; rounds: runtime 38, oracle 40; 
# random scenario, seed 1592
scenario: random_1592
task:
  task: random_1592
  tree: "(WHILE (WHILE (WHILE (THEN (WHILE (AND b0 b1) m0) (THEN (AND b2 b3) (THEN b4 b0)) (AND (OR b5 b6) (OR b7 w8) (WHILE b2 m1)) (WHILE (AND b9 b10 b11 b12) m2)) m3) m4) b13)"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.0.0.3.0": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 3, effects: ["p0"]}
    b1: {duration: 1.5, resources: [body, right_arm]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [right_arm], suitability: 3}
    b2: {duration: 1.5, effects: ["p1"], resources: [left_arm, right_arm], capabilities: [lift], suitability: 3}
    b3: {duration: 3, capabilities: [lift]}
    b4: {duration: 3, effects: ["p2"]}
    b5: {duration: 0.5, capabilities: [camera, lift]}
    b6: {duration: 3, effects: ["p3", "h0"], resources: [left_arm, right_arm], capabilities: [lift]}
    b7: {duration: 1, effects: ["!h0"], resources: [right_arm]}
    w8: {kind: condition, condition: p1, resources: [sensor]}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [right_arm], capabilities: [camera]}
    b9: {duration: 2, preconditions: ["p0"], effects: ["p4"], resources: [body, left_arm]}
    b10: {duration: 2}
    b11: {duration: 0.5, resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [camera]}
    b12: {duration: 3, preconditions: ["p1"], effects: ["!h0"], capabilities: [arm]}
    m2: {kind: maintain, condition: h2, duration: 0.5}
    m3: {kind: maintain, condition: h3, duration: 2, resources: [left_arm]}
    m4: {kind: maintain, condition: h4, duration: 3}
    b13: {duration: 1, effects: ["!h2"], resources: [right_arm], suitability: 0.5}
robots:
  - {id: r1, capabilities: [arm], speed: 0.5}
  - {id: r2, capabilities: [camera, lift]}
  - {id: r3, capabilities: [arm, camera, lift]}
  - {id: r4, capabilities: [lift], speed: 0.5}
  - {id: r5}
  - {id: r6, capabilities: [camera, lift]}
events:
  - {at: 3, set: {h3: false}}
  - {at: 4, set: {h0: false}}
  - {at: 8, set: {h2: false}}
clock: {kind: virtual}
seed: 1592
