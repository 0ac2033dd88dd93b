# oracle_test dense seed 258 (generator seed 2000258): behaviors of r1: runtime [b0 b2 b4 b5 w9 ], oracle [b0 b2 b4 b5 w3 w9 ]; behaviors of r2: runtime [b2 w3 ], oracle [b2 ]; 
# random scenario, seed 2000258
scenario: random_2000258
task:
  task: random_2000258
  tree:
    - "(AND b0 (THEN b1 b2 w3))"
    - "(THEN b4 (AND (OR b5 (THEN b6 b7) b8) (THEN b2 w9)))"
  goals: {"1.1.0.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, failure_rate: 0.4, max_retries: 0}
    b1: {duration: 2, collaboration: joint, min_agents: 3, max_agents: 3, object: o0, failure_rate: 0.2, max_retries: 0}
    b2: {duration: 1, effects: ["p0"], resources: [left_arm, right_arm]}
    w3: {kind: condition, condition: p0}
    b4: {duration: 3, resources: [left_arm], failure_rate: 0.2, max_retries: 1}
    b5: {duration: 1.5, collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [lift], failure_rate: 0.2, max_retries: 2}
    b6: {duration: 1.5, resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 3, object: o0, failure_rate: 0.2, max_retries: 1}
    b7: {duration: 3, suitability: 2}
    b8: {duration: 3, resources: [left_arm], collaboration: joint, min_agents: 4, max_agents: 5, object: o0}
    w9: {kind: condition, condition: p0, resources: [sensor]}
robots:
  - {id: r1, capabilities: [arm, camera, lift], position: [0, 3], speed: 0.5}
  - {id: r2, capabilities: [camera], position: [5, 0], speed: 0.5}
  - {id: r3, capabilities: [camera]}
  - {id: r4, capabilities: [camera], position: [4, 4]}
  - {id: r5, capabilities: [arm, lift], position: [0, 3], speed: 2}
world:
  objects: {o0: [1, 4]}
clock: {kind: virtual}
seed: 2000258
