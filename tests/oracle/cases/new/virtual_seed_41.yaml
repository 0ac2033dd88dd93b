# oracle_test virtual seed 41 (generator seed 41): makespan: runtime 5, oracle 8; behaviors of r1: runtime [b5 ], oracle [b5 b7 b9 ]; behaviors of r2: runtime [b6 b7 b8 b9 ], oracle [b6 b8 ]; behaviors of r3: runtime [b4 ], oracle [b4 b8 ]; behaviors of r4: runtime [b0 b8 ], oracle [b0 ]; 
# random scenario, seed 41
scenario: random_41
task:
  task: random_41
  tree:
    - "(OR b0 b1)"
    - "(AND b2 b3 (AND b4 b5) (THEN b6 b7 b8 b9))"
  behaviors:
    b0: {duration: 0.5, capabilities: [camera]}
    b1: {duration: 2}
    b2: {duration: 1, preconditions: ["u0"], effects: ["p1"], suitability: 0.5}
    b3: {duration: 0.5, suitability: 0.5}
    b4: {duration: 3, effects: ["p2"]}
    b5: {duration: 2, suitability: 3}
    b6: {duration: 1.5, effects: ["p3"], capabilities: [arm], suitability: 3}
    b7: {duration: 1, preconditions: ["p3"], effects: ["p4"], resources: [left_arm]}
    b8: {duration: 0.5, resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 3}
    b9: {duration: 2, preconditions: ["p4"]}
robots:
  - {id: r1, speed: 0.5}
  - {id: r2, capabilities: [arm, camera, lift]}
  - {id: r3, capabilities: [arm, camera]}
  - {id: r4, capabilities: [camera]}
  - {id: r5}
  - {id: r6, capabilities: [arm], speed: 2}
  - {id: r7, capabilities: [arm, camera, lift]}
clock: {kind: virtual}
seed: 41
