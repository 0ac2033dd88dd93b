# oracle_test virtual seed 1941 (generator seed 1941): makespan: runtime 8, oracle 10; behaviors of r1: runtime [b13 b2 b5 b6 ], oracle [b13 b2 b5 m1 ]; behaviors of r2: runtime [b10 m0 ], oracle [b10 b9 m0 ]; behaviors of r3: runtime [b0 b1 b10 b3 b4 b5 b7 b9 m1 ], oracle [b0 b1 b10 b3 b4 b5 b6 b7 ]; rounds: runtime 26, oracle 28; 
# random scenario, seed 1941
scenario: random_1941
task:
  task: random_1941
  tree: "(AND (THEN (OR b0 b0) b1 (AND b2 b3 (AND b4 b5)) b6) (THEN b7 (WHILE b8 m0) (WHILE b9 m1) b10) (OR (AND b9 b11 b11) b12 (THEN b13 b14)))"
  behaviors:
    b0: {duration: 2, capabilities: [arm, lift]}
    b1: {duration: 1.5}
    b2: {duration: 1.5, preconditions: ["i0"], capabilities: [camera], suitability: 0.5}
    b3: {duration: 2, effects: ["p0"], capabilities: [arm]}
    b4: {duration: 2, preconditions: ["!z1"], resources: [right_arm], capabilities: [lift], suitability: 3}
    b5: {duration: 3, preconditions: ["i0"], effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2}
    b6: {duration: 3, preconditions: ["i0"], resources: [body, right_arm], suitability: 2}
    b7: {duration: 1, resources: [left_arm], suitability: 0.5, object: o2}
    b8: {duration: 3, capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 0.5, suitability: 3}
    b9: {duration: 2, effects: ["p2"]}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [right_arm], object: o2}
    b10: {duration: 3, preconditions: ["e0"], collaboration: joint, min_agents: 2, max_agents: 3, capabilities: [arm]}
    b11: {duration: 2, effects: ["p3"], resources: [body, right_arm]}
    b12: {duration: 1.5, preconditions: ["!z0"], effects: ["h0"], capabilities: [lift], object: o1}
    b13: {duration: 2, effects: ["p4", "h1"], resources: [body, right_arm]}
    b14: {duration: 3, preconditions: ["e0", "u5"], effects: ["p6"], resources: [body, right_arm], object: o1}
robots:
  - {id: r1, capabilities: [camera, lift], position: [1, 2]}
  - {id: r2, capabilities: [arm, camera], position: [0, 6], speed: 0.5}
  - {id: r3, capabilities: [arm, camera, lift], position: [0, 0], speed: 2}
  - {id: r4, capabilities: [arm, camera], position: [5, 3]}
world:
  predicates: {e0: false, e1: false, i0: true}
  objects: {o0: [6, 0], o1: [6, 3], o2: [2, 1]}
events:
  - {at: 1, set: {h0: false}}
  - {at: 4, set: {e1: true}}
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 1941
