# oracle_test virtual seed 1211 (generator seed 1211): makespan: runtime 25, oracle 29; behaviors of r3: runtime [b11 ], oracle [b11 b12 ]; rounds: runtime 16, oracle 21; 
# random scenario, seed 1211
scenario: random_1211
task:
  task: random_1211
  tree: "(THEN (THEN (OR (AND b0 w1) (THEN b2 b3) (THEN b4 b5)) b6) (THEN b7 (OR b8 b9)) (WHILE (AND b10 (THEN b11 b12 b13) b14) m0))"
  goals: {"0": {name: g0, collaboration: joint}, "0.2.0": {name: g1, collaboration: exclusive}, "0.2.0.1": {name: g2, collaboration: joint}}
  behaviors:
    b0: {duration: 3, preconditions: ["i1"], resources: [body, right_arm], capabilities: [arm]}
    w1: {kind: condition, condition: i0, resources: [sensor]}
    b2: {duration: 3, suitability: 2}
    b3: {duration: 1.5, collaboration: joint, min_agents: 2, max_agents: 3}
    b4: {duration: 1, effects: ["p0"], capabilities: [lift]}
    b5: {duration: 1, preconditions: ["i0"], capabilities: [arm]}
    b6: {duration: 3, preconditions: ["!z2"], effects: ["p1"]}
    b7: {duration: 3, effects: ["p2"], resources: [body, left_arm]}
    b8: {duration: 3, collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [arm]}
    b9: {duration: 0.5, effects: ["p3"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 3}
    b10: {duration: 3, effects: ["p4"], resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b11: {duration: 1, resources: [left_arm, right_arm], capabilities: [camera], suitability: 3}
    b12: {duration: 2, resources: [left_arm]}
    b13: {duration: 1, preconditions: ["i1"], effects: ["p5"], suitability: 0.5}
    b14: {duration: 2, effects: ["p6"], resources: [body, left_arm], capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm, camera, lift], speed: 0.5}
  - {id: r2, capabilities: [lift], speed: 0.5}
  - {id: r3, capabilities: [arm, camera, lift], speed: 0.5}
  - {id: r4, capabilities: [arm, lift]}
  - {id: r5, capabilities: [lift]}
  - {id: r6, capabilities: [arm, camera, lift]}
  - {id: r7, capabilities: [arm], suitability: {b2: 0.5}}
  - {id: r8, capabilities: [arm]}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 1211
