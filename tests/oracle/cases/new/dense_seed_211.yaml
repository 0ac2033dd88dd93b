# oracle_test dense seed 211 (generator seed 2000211): behaviors of r1: runtime [b0 b1 b2 b5 m1 ], oracle [b0 b1 b2 b5 b6 m1 ]; behaviors of r2: runtime [b0 b10 b6 ], oracle [b0 b10 ]; 
# random scenario, seed 2000211
scenario: random_2000211
task:
  task: random_2000211
  tree: "(THEN (WHILE (OR (AND b0 b1 b2) (WHILE (THEN w3 b0 b0 b4) m0)) m1) (WHILE (WHILE (THEN (THEN b5 b6) (OR w7 b8 b9) (THEN b10 (WHILE (AND b11 b12) b8))) m2) m3))"
  goals: {"0.0.0.0": {name: g0, collaboration: joint}, "0.0.0.1.0": {name: g1, collaboration: exclusive}, "0.1.0.0": {name: g2, collaboration: joint}, "0.1.0.0.2.1": {name: g3, collaboration: exclusive}, "0.1.0.0.2.1.0": {name: g4, collaboration: joint}}
  behaviors:
    b0: {duration: 1, resources: [left_arm], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 2}
    b1: {duration: 2, preconditions: ["e1"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 2, object: o1}
    b2: {duration: 0.5, preconditions: ["e1"], effects: ["p0"], suitability: 3, object: o1, failure_rate: 0.6, max_retries: 1}
    w3: {kind: condition, condition: e0, suitability: 3}
    b4: {duration: 3, effects: ["p1"], resources: [body, left_arm], suitability: 2, object: o1, failure_rate: 0.6, max_retries: 1}
    m0: {kind: maintain, condition: h0, duration: 3, capabilities: [camera]}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [right_arm], capabilities: [camera]}
    b5: {duration: 0.5, resources: [right_arm], object: o0}
    b6: {duration: 1, effects: ["p2", "h0"], resources: [right_arm]}
    w7: {kind: condition, condition: e1, resources: [sensor], capabilities: [lift, arm], object: o0}
    b8: {duration: 0.5, effects: ["p3", "!h1"], capabilities: [arm], failure_rate: 0.6, max_retries: 1}
    b9: {duration: 3, preconditions: ["p2"], effects: ["p4"], resources: [left_arm], object: o0}
    b10: {duration: 1, effects: ["p5"], collaboration: joint, min_agents: 2, max_agents: 3, capabilities: [lift], suitability: 2, failure_rate: 0.2, max_retries: 2}
    b11: {duration: 2, preconditions: ["h0"], object: o0}
    b12: {duration: 1, preconditions: ["e1"], resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    m2: {kind: maintain, condition: h2, duration: 1.5, object: o1}
    m3: {kind: maintain, condition: h3, duration: 3, resources: [left_arm], capabilities: [lift], object: o1}
robots:
  - {id: r1, capabilities: [camera], suitability: {w3: 0.5}}
  - {id: r2, capabilities: [lift], position: [4, 4]}
  - {id: r3, capabilities: [camera, lift], position: [5, 5], speed: 0.5}
  - {id: r4, capabilities: [arm, camera], position: [2, 3], speed: 0.5}
  - {id: r5, capabilities: [arm, lift], position: [0, 3]}
world:
  predicates: {e0: false, e1: false}
  objects: {o0: [5, 6], o1: [5, 5]}
events:
  - {at: 2, set: {h3: false}}
  - {at: 2.5, set: {e0: true}}
  - {at: 3, set: {e1: true}}
  - {at: 3, set: {h0: false}}
  - {at: 5, set: {h2: false}}
clock: {kind: virtual}
seed: 2000211
