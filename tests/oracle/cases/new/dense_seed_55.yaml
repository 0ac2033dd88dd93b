# oracle_test dense seed 55 (generator seed 2000055): outcome: runtime failed, oracle done; makespan: runtime 9.5, oracle 11.5; behaviors of r1: runtime [b3 b8 b9 w0 ], oracle [b12 b14 b3 b8 b9 m0 w0 w11 ]; behaviors of r2: runtime [b1 b2 b8 b9 ], oracle [b1 b10 b14 b2 b8 b9 ]; behaviors of r3: runtime [b9 ], oracle [b14 b4 b7 b9 ]; behaviors of r4: runtime [b5 b9 ], oracle [b5 b6 b9 ]; rounds: runtime 19, oracle 29; 
# random scenario, seed 2000055
scenario: random_2000055
task:
  task: random_2000055
  tree:
    - "(WHILE (THEN (AND w0 b1 b2) (AND b3 b4 (THEN b5 b6))) m0)"
    - "(THEN (WHILE (AND b7 b8) b9) (THEN b10 w11 b12 (OR b13 b14 w15)))"
  goals: {"0.0.1": {name: g0, collaboration: joint}, "1.0": {name: g1, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: i0, capabilities: [lift]}
    b1: {duration: 2, resources: [left_arm], capabilities: [lift]}
    b2: {duration: 0.5, effects: ["p0"], capabilities: [camera], suitability: 3}
    b3: {duration: 1, suitability: 2, failure_rate: 0.2, max_retries: 0}
    b4: {duration: 3, preconditions: ["!z0"], effects: ["p1"], resources: [right_arm]}
    b5: {duration: 1.5, resources: [body, right_arm], failure_rate: 0.6, max_retries: 1}
    b6: {duration: 3, resources: [body, right_arm]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm], suitability: 0.5}
    b7: {duration: 1.5, effects: ["p2"], resources: [right_arm], failure_rate: 0.6, max_retries: 2}
    b8: {duration: 0.5, collaboration: joint, min_agents: 2, max_agents: 2, suitability: 2}
    b9: {duration: 0.5, preconditions: ["i0"], effects: ["p3"], resources: [body, left_arm], collaboration: joint, min_agents: 3, max_agents: 4, failure_rate: 0.4, max_retries: 0}
    b10: {duration: 2, resources: [right_arm]}
    w11: {kind: condition, condition: i0, suitability: 3}
    b12: {duration: 0.5, effects: ["p4"], suitability: 3, failure_rate: 0.4, max_retries: 0}
    b13: {duration: 1, effects: ["!h0"], failure_rate: 0.2, max_retries: 1}
    b14: {duration: 2, collaboration: joint, min_agents: 3, max_agents: 3, suitability: 2, failure_rate: 0.2, max_retries: 2}
    w15: {kind: condition, condition: p2, resources: [sensor]}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [camera, lift], speed: 0.5}
  - {id: r3, capabilities: [lift]}
  - {id: r4, capabilities: [camera]}
  - {id: r5, capabilities: [arm, lift], speed: 0.5}
world:
  predicates: {i0: true}
events:
  - {at: 1, set: {h0: false}}
clock: {kind: virtual}
seed: 2000055
