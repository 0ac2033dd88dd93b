# oracle_test virtual seed 76 (generator seed 76): behaviors of r4: runtime [b11 b13 b14 ], oracle [b11 b13 b8 ]; behaviors of r6: runtime [], oracle [b14 ]; rounds: runtime 17, oracle 24; 
# random scenario, seed 76
scenario: random_76
task:
  task: random_76
  tree: "(AND (THEN b0 (WHILE b1 b2) b3 b4) (WHILE (THEN (OR b5 b6 b7) (THEN b8 b9) b10) m0) (AND b11 (AND b12 b13) (AND b14 b15)))"
  behaviors:
    b0: {duration: 1.5, preconditions: ["e0"]}
    b1: {duration: 3, resources: [body, right_arm]}
    b2: {duration: 2, preconditions: ["e0"], failure_rate: 0.4, max_retries: 0}
    b3: {duration: 1, preconditions: ["!z0"]}
    b4: {duration: 1.5, effects: ["p0"], resources: [body, left_arm], capabilities: [camera]}
    b5: {duration: 0.5, capabilities: [camera]}
    b6: {duration: 1.5, preconditions: ["e1"], resources: [left_arm], suitability: 3, object: o1}
    b7: {duration: 2, effects: ["p1"], suitability: 0.5}
    b8: {duration: 2, preconditions: ["e1"], effects: ["p2"], object: o0, failure_rate: 0.4, max_retries: 0}
    b9: {duration: 1, collaboration: joint, min_agents: 3, max_agents: 4, object: o2}
    b10: {duration: 3, preconditions: ["e0"], effects: ["p3"], suitability: 3, failure_rate: 0.6, max_retries: 0}
    m0: {kind: maintain, condition: h0, duration: 1, capabilities: [camera], suitability: 2}
    b11: {duration: 1, preconditions: ["e0"], resources: [left_arm, right_arm], suitability: 2}
    b12: {duration: 1.5, effects: ["p4"], capabilities: [camera, lift], object: o1}
    b13: {duration: 1.5, preconditions: ["!z0"], object: o2}
    b14: {duration: 1.5, preconditions: ["e1"], collaboration: joint, min_agents: 2, max_agents: 3, object: o2}
    b15: {duration: 1, effects: ["p5"]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [3, 6]}
  - {id: r2, capabilities: [camera, lift], position: [2, 5]}
  - {id: r3, capabilities: [camera], position: [6, 0], speed: 2}
  - {id: r4, capabilities: [arm], speed: 2}
  - {id: r5, capabilities: [camera, lift], position: [1, 5]}
  - {id: r6, capabilities: [arm, lift], position: [1, 0]}
  - {id: r7, capabilities: [arm, camera], position: [4, 6]}
world:
  predicates: {e0: false, e1: false, h0: true}
  objects: {o0: [2, 1], o1: [3, 3], o2: [5, 2]}
events:
  - {at: 0.5, set: {e0: true}}
  - {at: 2.5, set: {e1: true}}
clock: {kind: virtual}
seed: 76
