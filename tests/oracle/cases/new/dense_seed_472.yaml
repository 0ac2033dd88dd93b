# oracle_test dense seed 472 (generator seed 2000472): behaviors of r2: runtime [b1 m0 ], oracle [m0 ]; behaviors of r4: runtime [b0 ], oracle [b0 b1 ]; 
# random scenario, seed 2000472
scenario: random_2000472
task:
  task: random_2000472
  tree: "(THEN (WHILE (WHILE (THEN b0 b1) m0) m1) (OR b2 (AND b3 w4)))"
  goals: {"0.0.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["e0"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 2, failure_rate: 0.4, max_retries: 0}
    b1: {duration: 1.5, preconditions: ["i1", "!z2"], collaboration: joint, min_agents: 4, max_agents: 4}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
    m1: {kind: maintain, condition: h1, duration: 1.5, resources: [left_arm], capabilities: [arm]}
    b2: {duration: 0.5, preconditions: ["i0"], effects: ["p0"], resources: [body, right_arm]}
    b3: {duration: 1.5, preconditions: ["i0", "!z0"], effects: ["p1", "!h0"], suitability: 2}
    w4: {kind: condition, condition: i0, capabilities: [lift], suitability: 0.5}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [arm, camera, lift]}
  - {id: r3, capabilities: [arm, camera]}
  - {id: r4}
  - {id: r5, capabilities: [lift]}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 1, set: {h1: false}}
  - {at: 2, set: {e0: true}}
clock: {kind: virtual}
seed: 2000472
