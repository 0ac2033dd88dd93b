# oracle_test dense seed 937 (generator seed 2000937): behaviors of r1: runtime [b0 b10 b11 b12 b4 m2 w8 ], oracle [b0 b10 b11 b12 b4 m2 w8 w9 ]; behaviors of r2: runtime [b0 b12 m1 w9 ], oracle [b0 b12 m1 ]; rounds: runtime 18, oracle 17; 
# random scenario, seed 2000937
scenario: random_2000937
task:
  task: random_2000937
  tree:
    - "(WHILE (THEN (WHILE (WHILE (OR b0 (OR b0 b1 b2) (WHILE b3 m0)) b4) m1) (THEN (WHILE (OR w5 b6 b7 w8) m2) (AND w9 b10 b11))) m3)"
    - "b12"
  goals: {"0.0.1": {name: g0, collaboration: joint}, "0.0.1.0": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, collaboration: joint, min_agents: 3, max_agents: 3}
    b1: {duration: 0.5, suitability: 0.5}
    b2: {duration: 2, preconditions: ["e0"], resources: [right_arm]}
    b3: {duration: 0.5, preconditions: ["e0"], effects: ["p0"], resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [right_arm], suitability: 3, object: o0}
    b4: {duration: 2, effects: ["p1"], resources: [body, left_arm]}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm], suitability: 2, object: o0}
    w5: {kind: condition, condition: e0, capabilities: [arm], object: o0}
    b6: {duration: 3, preconditions: ["e0", "!z2"], capabilities: [arm], object: o0}
    b7: {duration: 2, resources: [left_arm, right_arm], suitability: 0.5, object: o0}
    w8: {kind: condition, condition: e0, resources: [sensor]}
    m2: {kind: maintain, condition: h2, duration: 1, resources: [right_arm], suitability: 0.5}
    w9: {kind: condition, condition: e0, resources: [sensor], suitability: 2, object: o0}
    b10: {duration: 3, preconditions: ["e0"], resources: [body, left_arm], capabilities: [arm]}
    b11: {duration: 1.5, preconditions: ["e0"], resources: [left_arm, right_arm], capabilities: [arm], suitability: 3, object: o0}
    m3: {kind: maintain, condition: h3, duration: 1, resources: [left_arm]}
    b12: {duration: 3, resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera]}
robots:
  - {id: r1, capabilities: [arm, camera], position: [0, 5]}
  - {id: r2, capabilities: [camera], position: [4, 3]}
  - {id: r3, capabilities: [arm], position: [1, 5]}
world:
  predicates: {e0: false, h2: true}
  objects: {o0: [2, 1]}
events:
  - {at: 1, set: {e0: true}}
  - {at: 1.5, set: {h0: true}}
  - {at: 3, set: {h0: false}}
  - {at: 6, set: {h1: false}}
clock: {kind: virtual}
seed: 2000937
