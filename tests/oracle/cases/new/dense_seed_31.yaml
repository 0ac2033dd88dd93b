# oracle_test dense seed 31 (generator seed 2000031): makespan: runtime 3.5, oracle 5; behaviors of r1: runtime [b4 b5 b9 w0 w8 ], oracle [b10 b4 b5 b9 w0 ]; behaviors of r2: runtime [b10 b9 ], oracle [b3 b9 ]; behaviors of r3: runtime [b3 b9 m0 w1 w6 ], oracle [b10 b9 m0 w1 w6 w8 ]; behaviors of r5: runtime [b10 w2 ], oracle [w2 ]; rounds: runtime 21, oracle 29; 
# random scenario, seed 2000031
scenario: random_2000031
task:
  task: random_2000031
  tree: "(AND (THEN w0 w1 w2 b3) b4 (THEN (WHILE b5 m0) w6 (OR b7 w8)) (THEN b9 b4 b10))"
  behaviors:
    w0: {kind: condition, condition: i1, resources: [sensor], suitability: 0.5}
    w1: {kind: condition, condition: i1, resources: [sensor], capabilities: [arm]}
    w2: {kind: condition, condition: i0, suitability: 0.5}
    b3: {duration: 1.5, preconditions: ["i1"], suitability: 3, failure_rate: 0.6, max_retries: 2}
    b4: {duration: 1.5, resources: [body, left_arm]}
    b5: {duration: 1.5, preconditions: ["i0"], resources: [body, left_arm], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm], capabilities: [arm]}
    w6: {kind: condition, condition: i1, capabilities: [arm], suitability: 2}
    b7: {duration: 3, preconditions: ["e0"], effects: ["p0"], collaboration: joint, min_agents: 4, max_agents: 4, suitability: 2}
    w8: {kind: condition, condition: i1, resources: [sensor], suitability: 3}
    b9: {duration: 0.5, preconditions: ["i0", "!z1"], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 3, failure_rate: 0.4, max_retries: 2}
    b10: {duration: 1.5, preconditions: ["i1"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 0.5, failure_rate: 0.6, max_retries: 2}
robots:
  - {id: r1, capabilities: [camera, lift], position: [3, 1]}
  - {id: r2, position: [0, 2], speed: 2}
  - {id: r3, capabilities: [arm, camera], position: [0, 1]}
  - {id: r4, position: [3, 5], speed: 0.5}
  - {id: r5, capabilities: [camera], position: [5, 2], suitability: {b7: 0.5}}
  - {id: r6, capabilities: [arm, lift], position: [4, 0], speed: 0.5}
  - {id: r7, capabilities: [arm], position: [5, 2]}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 1, set: {e0: true}}
clock: {kind: virtual}
seed: 2000031
