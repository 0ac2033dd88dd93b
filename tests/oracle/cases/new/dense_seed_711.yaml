# oracle_test dense seed 711 (generator seed 2000711): behaviors of r1: runtime [b0 b12 b5 b6 b8 m0 w11 w4 w9 ], oracle [b0 b1 b12 b5 b6 b8 m0 w11 w4 w9 ]; rounds: runtime 14, oracle 16; 
# random scenario, seed 2000711
scenario: random_2000711
task:
  task: random_2000711
  tree: "(AND (OR (OR b0 b1) b2 b3) (AND w4 (THEN b5 b6) b7) (AND b8 w9) (WHILE (OR b10 (THEN w11 b12 b0) w13) m0))"
  goals: {"0": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1.5, effects: ["p0"], object: o0}
    b1: {duration: 1, resources: [left_arm], object: o0, failure_rate: 0.4, max_retries: 1}
    b2: {duration: 2, preconditions: ["i0"], resources: [body, left_arm], object: o0, failure_rate: 0.6, max_retries: 1}
    b3: {duration: 1, resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 5, suitability: 2, object: o0, failure_rate: 0.4, max_retries: 1}
    w4: {kind: condition, condition: i0, resources: [sensor]}
    b5: {duration: 2, preconditions: ["i1"], resources: [body, left_arm], suitability: 3}
    b6: {duration: 0.5, preconditions: ["i0"], effects: ["p1"], capabilities: [lift]}
    b7: {duration: 0.5, effects: ["p2"], capabilities: [arm]}
    b8: {duration: 3, failure_rate: 0.4, max_retries: 1}
    w9: {kind: condition, condition: i0, resources: [sensor]}
    b10: {duration: 3, effects: ["p3"], collaboration: joint, min_agents: 3, max_agents: 4, object: o0, failure_rate: 0.4, max_retries: 0}
    w11: {kind: condition, condition: i1, resources: [sensor], capabilities: [lift]}
    b12: {duration: 0.5, resources: [body, right_arm], suitability: 3, object: o0, failure_rate: 0.6, max_retries: 0}
    w13: {kind: condition, condition: i0, resources: [sensor], object: o0}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [5, 3]}
  - {id: r2, capabilities: [lift], position: [1, 3], speed: 2}
  - {id: r3, capabilities: [arm], position: [0, 1]}
  - {id: r4, capabilities: [camera, lift]}
  - {id: r5, capabilities: [arm, camera, lift], position: [2, 2], speed: 0.5}
  - {id: r6, capabilities: [camera, lift], position: [4, 3]}
  - {id: r7, capabilities: [camera, lift], position: [4, 4]}
  - {id: r8, capabilities: [arm, camera, lift], position: [6, 6], speed: 0.5}
world:
  predicates: {i0: true, i1: true}
  objects: {o0: [0, 1]}
events:
  - {at: 4.5, set: {h0: true}}
clock: {kind: virtual}
seed: 2000711
