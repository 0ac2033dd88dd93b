# oracle_test virtual seed 1730 (generator seed 1730): makespan: runtime 19.5, oracle 21.5; behaviors of r1: runtime [b10 b12 b13 b5 b6 b7 b8 b9 m0 ], oracle [b1 b10 b12 b13 b5 b6 b7 b8 b9 m0 ]; behaviors of r2: runtime [b0 b1 b2 ], oracle [b0 b2 ]; 
# random scenario, seed 1730
scenario: random_1730
task:
  task: random_1730
  tree: "(AND (WHILE (AND (THEN b0 b1) (AND b0 b2 b3) b4) m0) (AND (THEN b5 b6 b7 b8) (AND b9 (OR b10 b11) b12 b13)))"
  goals: {"0.1": {name: g0, collaboration: exclusive}, "0.1.1.1": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1.5, resources: [left_arm, right_arm], suitability: 2}
    b1: {duration: 2, preconditions: ["e1"], resources: [right_arm], capabilities: [camera]}
    b2: {duration: 1.5, capabilities: [arm, camera]}
    b3: {duration: 1.5, resources: [body, left_arm]}
    b4: {duration: 3, resources: [left_arm, right_arm], collaboration: joint, min_agents: 3, max_agents: 3}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
    b5: {duration: 2, effects: ["!h0"]}
    b6: {duration: 1, capabilities: [camera, lift]}
    b7: {duration: 0.5, preconditions: ["e1"], resources: [body, right_arm], capabilities: [camera]}
    b8: {duration: 1.5, resources: [left_arm, right_arm]}
    b9: {duration: 0.5, resources: [left_arm, right_arm]}
    b10: {duration: 0.5, preconditions: ["e0"], resources: [right_arm]}
    b11: {duration: 3, effects: ["p0"], capabilities: [camera]}
    b12: {duration: 0.5, capabilities: [camera]}
    b13: {duration: 1.5, capabilities: [lift, camera]}
robots:
  - {id: r1, capabilities: [camera, lift], speed: 0.5}
  - {id: r2, capabilities: [arm, camera]}
  - {id: r3, capabilities: [camera], speed: 2, suitability: {m0: 0.5}}
  - {id: r4, capabilities: [camera]}
  - {id: r5, capabilities: [arm, camera, lift], speed: 0.5}
  - {id: r6, capabilities: [camera]}
  - {id: r7, capabilities: [arm, camera, lift]}
  - {id: r8, capabilities: [camera, lift]}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 3, set: {e0: true}}
  - {at: 4, set: {e1: true}}
  - {at: 8, set: {h0: false}}
clock: {kind: virtual}
seed: 1730
