# oracle_test virtual seed 62 (generator seed 62): behaviors of r1: runtime [b0 m0 ], oracle [b5 b8 m0 ]; behaviors of r2: runtime [b5 b6 b8 b9 m2 ], oracle [b0 b6 b9 m2 ]; rounds: runtime 30, oracle 32; 
# random scenario, seed 62
scenario: random_62
task:
  task: random_62
  tree: "(WHILE (WHILE (AND (WHILE (THEN b0 b1) m0) (THEN b2 b3 (AND b4 b5)) (THEN b6 (AND b7 b5)) (AND (WHILE b8 b9) (WHILE (WHILE b10 m1) m2))) m3) m4)"
  goals: {"0.0.0.0": {name: g0, collaboration: joint}, "0.0.0.1": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, effects: ["p0"], capabilities: [camera]}
    b1: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 3, capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [right_arm], capabilities: [camera], suitability: 3}
    b2: {duration: 2, preconditions: ["e1"]}
    b3: {duration: 1.5, effects: ["p1"], resources: [left_arm], collaboration: joint, min_agents: 4, max_agents: 5}
    b4: {duration: 1.5, capabilities: [camera]}
    b5: {duration: 2, effects: ["p2"]}
    b6: {duration: 3, effects: ["!h0"], resources: [left_arm]}
    b7: {duration: 2, effects: ["p3"]}
    b8: {duration: 1.5, capabilities: [camera]}
    b9: {duration: 0.5, resources: [body, right_arm], suitability: 0.5}
    b10: {duration: 1.5, effects: ["p4"], resources: [right_arm], capabilities: [arm]}
    m1: {kind: maintain, condition: h1, duration: 0.5, capabilities: [arm]}
    m2: {kind: maintain, condition: h2, duration: 3, resources: [left_arm], capabilities: [camera]}
    m3: {kind: maintain, condition: h3, duration: 1, resources: [right_arm], capabilities: [arm]}
    m4: {kind: maintain, condition: h4, duration: 1, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [camera], position: [3, 3]}
  - {id: r2, capabilities: [camera, lift], speed: 0.5, suitability: {b3: 0.5}}
  - {id: r3, capabilities: [arm], position: [2, 5]}
  - {id: r4, capabilities: [arm, lift], position: [3, 2]}
  - {id: r5, capabilities: [arm], position: [4, 0], speed: 0.5, suitability: {b10: 0.5}}
  - {id: r6, capabilities: [lift], position: [2, 1], speed: 2, suitability: {b7: 2}}
  - {id: r7, position: [5, 6]}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 4, set: {e0: true}}
  - {at: 4, set: {e1: true}}
  - {at: 5, set: {h4: false}}
  - {at: 7, set: {h2: true}}
  - {at: 8, set: {h2: false}}
clock: {kind: virtual}
seed: 62
