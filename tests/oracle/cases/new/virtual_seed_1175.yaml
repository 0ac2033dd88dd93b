# oracle_test virtual seed 1175 (generator seed 1175): makespan: runtime 15, oracle 14; behaviors of r1: runtime [b10 b11 b12 b13 b4 b5 b6 b8 b9 m0 m1 m2 ], oracle [b10 b11 b12 b13 b4 b5 b6 b9 m0 m1 m2 ]; behaviors of r2: runtime [b5 b6 ], oracle [b5 b6 b8 ]; 
# random scenario, seed 1175
scenario: random_1175
task:
  task: random_1175
  tree: "(THEN (OR (THEN b0 b1 b2 b3) b4) (THEN (WHILE b5 b6) (WHILE (OR b7 b8) m0)) (WHILE (THEN b9 (THEN b10 b11) (WHILE b12 m1)) m2) b13)"
  goals: {"0.1": {name: g0, collaboration: joint}, "0.1.1.0": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 3, effects: ["p0"], capabilities: [lift], suitability: 0.5}
    b1: {duration: 3, preconditions: ["i0"]}
    b2: {duration: 2, preconditions: ["u1"], effects: ["p2"], resources: [left_arm], capabilities: [arm]}
    b3: {duration: 1.5, capabilities: [arm]}
    b4: {duration: 1, preconditions: ["i1"], resources: [left_arm]}
    b5: {duration: 3, collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [arm]}
    b6: {duration: 2, collaboration: joint, min_agents: 4, max_agents: 4}
    b7: {duration: 1, effects: ["p3"], suitability: 0.5}
    b8: {duration: 2}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], suitability: 3}
    b9: {duration: 1, preconditions: ["!z0"], effects: ["p4"], capabilities: [lift]}
    b10: {duration: 2, effects: ["p5"], capabilities: [arm], suitability: 0.5}
    b11: {duration: 1}
    b12: {duration: 1.5, effects: ["p6"]}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm], suitability: 0.5}
    m2: {kind: maintain, condition: h2, duration: 3, resources: [right_arm], capabilities: [lift]}
    b13: {duration: 2, preconditions: ["i0"], resources: [left_arm, right_arm], suitability: 3}
robots:
  - {id: r1, capabilities: [arm, camera, lift]}
  - {id: r2, capabilities: [arm], speed: 2, suitability: {b13: 0.5}}
  - {id: r3, capabilities: [arm]}
  - {id: r4, speed: 2}
  - {id: r5, capabilities: [camera, lift]}
world:
  predicates: {h2: true, i0: true, i1: true}
clock: {kind: virtual}
seed: 1175
