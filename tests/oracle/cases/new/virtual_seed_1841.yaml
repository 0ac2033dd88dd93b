# oracle_test virtual seed 1841 (generator seed 1841): makespan: runtime 6, oracle 10; behaviors of r1: runtime [b1 ], oracle [b1 b2 b6 ]; behaviors of r2: runtime [b2 m0 ], oracle [b3 m0 ]; behaviors of r3: runtime [], oracle [b0 ]; behaviors of r4: runtime [], oracle [b0 ]; rounds: runtime 9, oracle 14; 
# random scenario, seed 1841
scenario: random_1841
task:
  task: random_1841
  tree: "(THEN (THEN (AND b0 (THEN b1 b2) (WHILE b3 m0)) (OR b4 w5 b6) (THEN b7 b8 b9)) (OR (THEN (WHILE b10 m1) b11) b12 (OR b13 w14) (THEN (OR b15 b16 b17 b18) b19)))"
  goals: {"0.0.0.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["e0"], collaboration: joint, min_agents: 2, max_agents: 2, failure_rate: 0.6, max_retries: 0}
    b1: {duration: 3, preconditions: ["i0"], effects: ["p0"], resources: [left_arm]}
    b2: {duration: 3, effects: ["p1"]}
    b3: {duration: 0.5, preconditions: ["e0"], effects: ["p2"], capabilities: [camera], failure_rate: 0.4, max_retries: 0}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm]}
    b4: {duration: 3, effects: ["p3"]}
    w5: {kind: condition, condition: p1, capabilities: [arm, camera]}
    b6: {duration: 0.5, preconditions: ["p2"]}
    b7: {duration: 3, capabilities: [arm], failure_rate: 0.6, max_retries: 0}
    b8: {duration: 3}
    b9: {duration: 0.5}
    b10: {duration: 3, resources: [body, left_arm], failure_rate: 0.6, max_retries: 0}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [right_arm], suitability: 2}
    b11: {duration: 1.5, preconditions: ["e0"]}
    b12: {duration: 1, capabilities: [lift]}
    b13: {duration: 0.5, effects: ["p4"], resources: [body, right_arm]}
    w14: {kind: condition, condition: p0, capabilities: [camera]}
    b15: {duration: 1.5, preconditions: ["p0", "!z2"], effects: ["p5"]}
    b16: {duration: 0.5, preconditions: ["e0"], effects: ["!h1"], resources: [body, left_arm]}
    b17: {duration: 3, preconditions: ["p1"], effects: ["p6", "h0"], failure_rate: 0.4, max_retries: 1}
    b18: {duration: 1, resources: [body, left_arm]}
    b19: {duration: 3, preconditions: ["p2"]}
robots:
  - {id: r1, position: [0, 3]}
  - {id: r2, capabilities: [camera, lift], position: [6, 3]}
  - {id: r3, capabilities: [arm, camera, lift], position: [4, 2]}
  - {id: r4, capabilities: [arm, camera], position: [4, 1], speed: 0.5}
  - {id: r5, capabilities: [arm], position: [4, 1], speed: 2}
world:
  predicates: {e0: false, i0: true}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 1841
