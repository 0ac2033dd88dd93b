# oracle_test dense seed 354 (generator seed 2000354): behaviors of r1: runtime [b1 b2 b4 b5 b9 ], oracle [b1 b2 b5 b9 w6 ]; behaviors of r2: runtime [b10 b2 b4 b7 b8 w6 ], oracle [b10 b2 b4 b7 b8 ]; behaviors of r3: runtime [b7 b8 ], oracle [b4 b7 b8 ]; behaviors of r4: runtime [b7 b8 ], oracle [b4 b7 b8 ]; behaviors of r7: runtime [b4 ], oracle [b8 ]; rounds: runtime 16, oracle 18; 
# random scenario, seed 2000354
scenario: random_2000354
task:
  task: random_2000354
  tree:
    - "(OR b0 (THEN b1 (OR b2 b3) (AND b4 b5 w6)))"
    - "(AND (THEN b7 b8) (THEN b9 b10 b11))"
  behaviors:
    b0: {duration: 1.5, capabilities: [lift], suitability: 3, failure_rate: 0.2, max_retries: 2}
    b1: {duration: 1.5, effects: ["p0"], resources: [left_arm], capabilities: [arm], suitability: 3}
    b2: {duration: 0.5, effects: ["p1"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, failure_rate: 0.2, max_retries: 2}
    b3: {duration: 1.5, preconditions: ["u2"], resources: [left_arm], collaboration: joint, min_agents: 4, max_agents: 5, failure_rate: 0.2, max_retries: 0}
    b4: {duration: 1.5, preconditions: ["p0"], collaboration: joint, min_agents: 3, max_agents: 4}
    b5: {duration: 2, resources: [left_arm, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera], failure_rate: 0.4, max_retries: 2}
    w6: {kind: condition, condition: p0, resources: [sensor]}
    b7: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 3, failure_rate: 0.2, max_retries: 1}
    b8: {duration: 1, resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 5, failure_rate: 0.2, max_retries: 1}
    b9: {duration: 3, effects: ["p3"], suitability: 3}
    b10: {duration: 1.5, effects: ["p4"], resources: [right_arm], suitability: 0.5}
    b11: {duration: 3, failure_rate: 0.6, max_retries: 0}
robots:
  - {id: r1, capabilities: [arm, camera]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [arm, lift], speed: 0.5}
  - {id: r4, capabilities: [lift], suitability: {b0: 2}}
  - {id: r5, capabilities: [arm, camera, lift]}
  - {id: r6, capabilities: [arm]}
  - {id: r7, capabilities: [arm, camera]}
clock: {kind: virtual}
seed: 2000354
