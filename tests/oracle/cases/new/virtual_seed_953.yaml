# oracle_test virtual seed 953 (generator seed 953): makespan: runtime 13, oracle 14; behaviors of r1: runtime [b14 b2 b4 b5 w1 w3 ], oracle [b14 b2 b5 b9 w1 ]; behaviors of r2: runtime [b2 b9 ], oracle [b2 ]; behaviors of r4: runtime [b2 ], oracle [b2 b4 w3 ]; rounds: runtime 22, oracle 24; 
# random scenario, seed 953
scenario: random_953
task:
  task: random_953
  tree: "(AND (THEN (AND b0 w1) (THEN b2 w3) (THEN b4 b5) (OR b6 b7 b8)) (THEN (THEN b2 b9) (OR b10 b11) (OR b12 b13 b14) b15))"
  behaviors:
    b0: {duration: 0.5, preconditions: ["i0"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [lift, camera]}
    w1: {kind: condition, condition: i0, resources: [sensor], capabilities: [arm]}
    b2: {duration: 3, effects: ["p0"], resources: [left_arm], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 2}
    w3: {kind: condition, condition: i0, resources: [sensor]}
    b4: {duration: 3, preconditions: ["p0", "!z1"], effects: ["p1"], capabilities: [arm]}
    b5: {duration: 3, effects: ["p2"], failure_rate: 0.6, max_retries: 1}
    b6: {duration: 2, preconditions: ["p1"], effects: ["p3"], resources: [body, left_arm], capabilities: [arm]}
    b7: {duration: 1, preconditions: ["!z2"], effects: ["p4"]}
    b8: {duration: 0.5}
    b9: {duration: 1.5, preconditions: ["p0"], resources: [body, right_arm]}
    b10: {duration: 2}
    b11: {duration: 0.5, preconditions: ["p0"], resources: [right_arm], capabilities: [camera]}
    b12: {duration: 1.5, preconditions: ["u5"], resources: [body, right_arm], capabilities: [camera]}
    b13: {duration: 2, preconditions: ["!z0"], effects: ["p6"], suitability: 0.5}
    b14: {duration: 3, preconditions: ["i0"], failure_rate: 0.4, max_retries: 2}
    b15: {duration: 2, capabilities: [lift, camera]}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [camera, lift]}
  - {id: r4, capabilities: [arm], speed: 0.5, suitability: {b13: 0.5}}
  - {id: r5, capabilities: [lift], speed: 2}
  - {id: r6, capabilities: [camera, lift], speed: 2, suitability: {b8: 2}}
  - {id: r7, capabilities: [arm, lift], speed: 0.5}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 953
