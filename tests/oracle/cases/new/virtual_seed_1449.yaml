# oracle_test virtual seed 1449 (generator seed 1449): outcome: runtime done, oracle stalled; makespan: runtime 18.5, oracle 13.5; behaviors of r1: runtime [b11 b12 b13 b14 b15 b19 b6 w18 ], oracle [b14 b15 b19 b6 w18 ]; behaviors of r2: runtime [b1 b3 m0 ], oracle [b1 b10 b11 b13 ]; behaviors of r3: runtime [b0 b16 b17 w2 w4 ], oracle [b0 b3 w2 ]; behaviors of r4: runtime [b10 b7 ], oracle [b5 b7 ]; behaviors of r5: runtime [b5 b6 b7 ], oracle [b16 b17 b6 b7 w4 ]; rounds: runtime 34, oracle 38; 
# random scenario, seed 1449
scenario: random_1449
task:
  task: random_1449
  tree: "(WHILE (AND (THEN (AND b0 b1 w2) (AND b3 w4 b5 b6)) (THEN (OR b7 b8 b9) (THEN b6 b10 b11 (WHILE b12 b13))) (THEN (THEN b14 b15) b16 (THEN b17 w18) b19)) m0)"
  goals: {"0.0.1.1.3": {name: g0, collaboration: exclusive}, "0.0.2.2": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["e0"], effects: ["p0"], resources: [left_arm]}
    b1: {duration: 1.5, preconditions: ["i0", "!z1"], suitability: 3}
    w2: {kind: condition, condition: e0, capabilities: [camera]}
    b3: {duration: 3}
    w4: {kind: condition, condition: i0, capabilities: [arm]}
    b5: {duration: 3, effects: ["p1"], capabilities: [arm]}
    b6: {duration: 1, resources: [right_arm], capabilities: [lift]}
    b7: {duration: 2, resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera]}
    b8: {duration: 1, preconditions: ["e0"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera]}
    b9: {duration: 3, preconditions: ["e0"]}
    b10: {duration: 3, preconditions: ["e0"], suitability: 3}
    b11: {duration: 1, effects: ["p2"], resources: [right_arm]}
    b12: {duration: 2, effects: ["p3"], resources: [left_arm, right_arm], capabilities: [camera]}
    b13: {duration: 1.5, effects: ["p4"]}
    b14: {duration: 1.5, suitability: 3}
    b15: {duration: 3, effects: ["p5"], capabilities: [camera], suitability: 3}
    b16: {duration: 3, resources: [body, right_arm]}
    b17: {duration: 2, capabilities: [arm, camera]}
    w18: {kind: condition, condition: i0, suitability: 0.5}
    b19: {duration: 2}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm], capabilities: [arm, camera]}
robots:
  - {id: r1, capabilities: [camera, lift]}
  - {id: r2, capabilities: [arm, camera]}
  - {id: r3, capabilities: [arm, camera], speed: 0.5}
  - {id: r4, capabilities: [arm, camera], speed: 0.5}
  - {id: r5, capabilities: [arm, camera, lift]}
  - {id: r6, capabilities: [arm, camera]}
world:
  predicates: {e0: false, i0: true}
events:
  - {at: 3, set: {e0: true}}
clock: {kind: virtual}
seed: 1449
