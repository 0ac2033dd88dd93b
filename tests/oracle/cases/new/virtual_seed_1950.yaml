# oracle_test virtual seed 1950 (generator seed 1950): behaviors of r2: runtime [b0 b0 ], oracle [b0 b10 ]; behaviors of r3: runtime [b0 b10 ], oracle [b0 ]; behaviors of r4: runtime [b0 ], oracle [b0 b0 b9 ]; behaviors of r6: runtime [b0 b9 ], oracle [b0 ]; 
# random scenario, seed 1950
scenario: random_1950
task:
  task: random_1950
  tree:
    - "b0"
    - "(AND (AND (THEN b0 w1) b2) (WHILE (OR (OR b3 b4 b5) (AND b6 b7)) m0) (THEN (THEN b8 b9) (OR b10 b11 b12)))"
  behaviors:
    b0: {duration: 3, collaboration: joint, min_agents: 3, max_agents: 4, object: o1}
    w1: {kind: condition, condition: i0, resources: [sensor]}
    b2: {duration: 1}
    b3: {duration: 1.5, resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2, object: o2}
    b4: {duration: 0.5}
    b5: {duration: 0.5, capabilities: [lift]}
    b6: {duration: 2, preconditions: ["!z0"], effects: ["p0"], suitability: 3, object: o0}
    b7: {duration: 2, preconditions: ["i0"], suitability: 0.5, object: o2}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], suitability: 3, object: o1}
    b8: {duration: 1.5, preconditions: ["i0"], resources: [left_arm, right_arm], capabilities: [arm, lift], object: o2}
    b9: {duration: 1.5, resources: [left_arm], capabilities: [camera]}
    b10: {duration: 0.5, effects: ["p1"], suitability: 2}
    b11: {duration: 2}
    b12: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2}
robots:
  - {id: r1, position: [2, 6]}
  - {id: r2, speed: 0.5}
  - {id: r3, position: [2, 4]}
  - {id: r4, capabilities: [camera], position: [3, 4]}
  - {id: r5, capabilities: [arm, lift], position: [1, 4], speed: 0.5, suitability: {b3: 2}}
  - {id: r6, capabilities: [camera], position: [6, 5]}
  - {id: r7, capabilities: [lift], position: [4, 4], speed: 0.5}
world:
  predicates: {e0: false, i0: true, i1: true}
  objects: {o0: [4, 1], o1: [2, 6], o2: [3, 6]}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 1950
