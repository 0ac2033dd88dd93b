# oracle_test virtual seed 1896 (generator seed 1896): makespan: runtime 6.5, oracle 5; behaviors of r1: runtime [b0 b1 b3 m0 ], oracle [b0 b1 b2 b3 m0 ]; behaviors of r5: runtime [b0 b2 ], oracle [b0 ]; 
# random scenario, seed 1896
scenario: random_1896
task:
  task: random_1896
  tree: "(THEN b0 (WHILE (THEN b1 b2) m0) (AND b3 b4))"
  goals: {"0.1.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2, effects: ["p0"], resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 5}
    b1: {duration: 2}
    b2: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm]}
    b3: {duration: 3, preconditions: ["p0"]}
    b4: {duration: 3, preconditions: ["p0"], resources: [left_arm, right_arm]}
robots:
  - {id: r1, capabilities: [arm, lift], speed: 2}
  - {id: r2, capabilities: [camera, lift], speed: 2}
  - {id: r3, capabilities: [camera, lift], position: [4, 2]}
  - {id: r4, capabilities: [arm], suitability: {b3: 0.5}}
  - {id: r5, capabilities: [arm], speed: 0.5}
  - {id: r6, capabilities: [arm, camera], position: [5, 1], speed: 2}
events:
  - {at: 4, set: {h0: false}}
clock: {kind: virtual}
seed: 1896
