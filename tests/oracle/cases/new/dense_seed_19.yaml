# oracle_test dense seed 19 (generator seed 2000019): behaviors of r1: runtime [b1 b3 b4 ], oracle [b2 b3 b4 b6 ]; behaviors of r2: runtime [b0 b2 b3 b5 b6 b7 ], oracle [b0 b1 b3 b5 b7 ]; 
# random scenario, seed 2000019
scenario: random_2000019
task:
  task: random_2000019
  tree: "(AND (THEN (WHILE b0 m0) (THEN b1 b2 b3) b4) (THEN b5 b6 b7 b8))"
  goals: {"0.0.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["i0"], effects: ["p0"], collaboration: joint, min_agents: 4, max_agents: 4, capabilities: [arm], failure_rate: 0.6, max_retries: 2}
    m0: {kind: maintain, condition: h0, duration: 0.5, capabilities: [camera]}
    b1: {duration: 2, effects: ["p1"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 4}
    b2: {duration: 3, suitability: 2}
    b3: {duration: 0.5, collaboration: joint, min_agents: 3, max_agents: 3, suitability: 0.5, failure_rate: 0.2, max_retries: 0}
    b4: {duration: 1.5, effects: ["p2"], failure_rate: 0.4, max_retries: 1}
    b5: {duration: 1.5, resources: [left_arm, right_arm], capabilities: [arm], suitability: 3}
    b6: {duration: 1.5, effects: ["p3", "!h0"], resources: [left_arm, right_arm], suitability: 3}
    b7: {duration: 1.5, effects: ["p4"], resources: [left_arm], capabilities: [arm], failure_rate: 0.4, max_retries: 1}
    b8: {duration: 3, resources: [body, right_arm], capabilities: [camera]}
robots:
  - {id: r1}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3, capabilities: [arm, camera, lift], speed: 0.5}
  - {id: r4, capabilities: [arm]}
  - {id: r5, capabilities: [arm], speed: 2}
  - {id: r6, capabilities: [camera, lift], speed: 0.5}
  - {id: r7, capabilities: [arm, camera, lift]}
world:
  predicates: {i0: true, i1: true}
clock: {kind: virtual}
seed: 2000019
