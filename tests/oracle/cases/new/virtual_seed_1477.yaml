# oracle_test virtual seed 1477 (generator seed 1477): makespan: runtime 7.5, oracle 9; behaviors of r1: runtime [b10 b9 m1 w14 ], oracle [b4 b4 m1 w14 ]; behaviors of r2: runtime [b3 b4 b4 b5 m0 ], oracle [b10 b3 b5 b9 m0 ]; 
# random scenario, seed 1477
scenario: random_1477
task:
  task: random_1477
  tree: "(WHILE (THEN (WHILE (THEN (OR b0 b1) (WHILE b2 m0)) m1) (AND (THEN b3 (AND b4 b5) b4) (WHILE (AND (AND b6 b7 b8) b9 b10) b1)) (WHILE (AND b11 b12 b13 w14) m2)) m3)"
  goals: {"0.0.2": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, effects: ["p0"]}
    b1: {duration: 0.5, effects: ["p1"], capabilities: [lift], failure_rate: 0.2, max_retries: 2}
    b2: {duration: 0.5, resources: [left_arm]}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm]}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [right_arm], capabilities: [camera]}
    b3: {duration: 1, effects: ["p2"], resources: [left_arm, right_arm], failure_rate: 0.2, max_retries: 0}
    b4: {duration: 3, resources: [body, right_arm]}
    b5: {duration: 1.5, preconditions: ["p2"], failure_rate: 0.4, max_retries: 2}
    b6: {duration: 1, effects: ["p3"]}
    b7: {duration: 3, effects: ["p4"]}
    b8: {duration: 1, effects: ["!h0"]}
    b9: {duration: 3, preconditions: ["!z2"], capabilities: [camera]}
    b10: {duration: 3, resources: [right_arm]}
    b11: {duration: 2, effects: ["p5", "h1"], capabilities: [arm], failure_rate: 0.4, max_retries: 1}
    b12: {duration: 2, collaboration: joint, min_agents: 3, max_agents: 3, suitability: 3}
    b13: {duration: 2, resources: [body, right_arm], suitability: 2}
    w14: {kind: condition, condition: p2, resources: [sensor]}
    m2: {kind: maintain, condition: h2, duration: 1, capabilities: [camera]}
    m3: {kind: maintain, condition: h3, duration: 0.5, resources: [left_arm], suitability: 0.5}
robots:
  - {id: r1, capabilities: [arm, camera], position: [6, 4]}
  - {id: r2, capabilities: [camera], position: [6, 4], speed: 2}
  - {id: r3, capabilities: [arm]}
  - {id: r4}
  - {id: r5, capabilities: [arm, lift]}
  - {id: r6, capabilities: [lift], position: [1, 3], suitability: {b11: 2}}
  - {id: r7, capabilities: [lift], position: [6, 5], speed: 2}
world:
  predicates: {h0: true, h1: true, h3: true}
events:
  - {at: 2, set: {h3: false}}
  - {at: 3, set: {h1: false}}
clock: {kind: virtual}
seed: 1477
