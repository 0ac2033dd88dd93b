# oracle_test virtual seed 1544 (generator seed 1544): behaviors of r3: runtime [m1 ], oracle [b8 m1 ]; behaviors of r7: runtime [b7 b8 ], oracle [b7 ]; 
# random scenario, seed 1544
scenario: random_1544
task:
  task: random_1544
  tree: "(AND (WHILE b0 m0) (THEN b1 b2) (WHILE (OR w3 b0) m1) (AND (OR b4 w5) b6 (THEN b7 b8)))"
  goals: {"0.0": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 0.5, effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm], capabilities: [arm]}
    b1: {duration: 2, resources: [body, right_arm], capabilities: [arm]}
    b2: {duration: 1, preconditions: ["!z0"], effects: ["p1"]}
    w3: {kind: condition, condition: i1, capabilities: [arm]}
    m1: {kind: maintain, condition: h1, duration: 3}
    b4: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 3, capabilities: [camera], suitability: 2}
    w5: {kind: condition, condition: i0}
    b6: {duration: 3, resources: [left_arm]}
    b7: {duration: 0.5, preconditions: ["i0"], capabilities: [camera]}
    b8: {duration: 0.5, resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 3}
robots:
  - {id: r1, capabilities: [arm, camera, lift], speed: 2}
  - {id: r2, capabilities: [camera, lift]}
  - {id: r3, suitability: {b2: 0.5}}
  - {id: r4, capabilities: [arm, camera]}
  - {id: r5, capabilities: [arm, camera], suitability: {b8: 2}}
  - {id: r6, capabilities: [arm, lift]}
  - {id: r7, capabilities: [arm, camera, lift]}
world:
  predicates: {i0: true, i1: true}
events:
  - {at: 7, set: {h1: true}}
clock: {kind: virtual}
seed: 1544
