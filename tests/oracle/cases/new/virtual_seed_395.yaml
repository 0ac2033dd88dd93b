# oracle_test virtual seed 395 (generator seed 395): makespan: runtime 3.5, oracle 3; behaviors of r2: runtime [b11 b12 b15 b2 b2 ], oracle [b11 b12 b2 b4 b5 ]; behaviors of r3: runtime [b11 b5 b7 b8 ], oracle [b11 b7 b8 ]; behaviors of r5: runtime [b11 b3 b4 ], oracle [b11 b15 b2 b3 ]; 
# random scenario, seed 395
scenario: random_395
task:
  task: random_395
  tree: "(WHILE (AND (AND (OR w0 b1) (THEN b2 b2) (THEN b3 b4 b5) b6) (AND (AND b7 b8 w9 b10) (WHILE b11 m0)) (AND b12 b13 b14 (WHILE b15 m1))) m2)"
  behaviors:
    w0: {kind: condition, condition: i0, capabilities: [arm]}
    b1: {duration: 2, preconditions: ["i1"], effects: ["p0"]}
    b2: {duration: 1, effects: ["p1"], capabilities: [lift]}
    b3: {duration: 1, suitability: 0.5}
    b4: {duration: 1}
    b5: {duration: 1, effects: ["p2"]}
    b6: {duration: 1}
    b7: {duration: 1, resources: [left_arm, right_arm], failure_rate: 0.2, max_retries: 1}
    b8: {duration: 1}
    w9: {kind: condition, condition: i0, resources: [sensor]}
    b10: {duration: 1, resources: [body, right_arm], capabilities: [arm]}
    b11: {duration: 2, preconditions: ["i1"], effects: ["p3"], collaboration: joint, min_agents: 4, max_agents: 4}
    m0: {kind: maintain, condition: h0, duration: 1.5, suitability: 3}
    b12: {duration: 1.5, resources: [left_arm, right_arm], capabilities: [camera]}
    b13: {duration: 1, resources: [left_arm], suitability: 0.5}
    b14: {duration: 1, preconditions: ["!z1"], resources: [body, right_arm]}
    b15: {duration: 0.5, resources: [body, right_arm], suitability: 2}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm], capabilities: [camera]}
    m2: {kind: maintain, condition: h2, duration: 0.5, resources: [right_arm], capabilities: [arm], suitability: 3}
robots:
  - {id: r1, capabilities: [arm, camera, lift], position: [0, 2]}
  - {id: r2, capabilities: [camera, lift], position: [1, 6], speed: 2}
  - {id: r3, capabilities: [lift], position: [2, 4]}
  - {id: r4, capabilities: [arm], position: [0, 5]}
  - {id: r5, capabilities: [camera, lift], position: [1, 0], speed: 2}
  - {id: r6, position: [3, 0], suitability: {b2: 0.5}}
world:
  predicates: {i0: true, i1: true}
clock: {kind: virtual}
seed: 395
