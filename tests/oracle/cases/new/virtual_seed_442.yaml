# oracle_test virtual seed 442 (generator seed 442): behaviors of r1: runtime [b0 b1 b10 b7 m0 ], oracle [b0 b1 b7 m0 ]; behaviors of r3: runtime [b2 ], oracle [b10 b2 ]; 
# random scenario, seed 442
scenario: random_442
task:
  task: random_442
  tree: "(AND (THEN b0 b1 (WHILE b2 m0)) (WHILE (THEN b3 (AND b4 b5)) b6) (THEN b7 (OR b8 b9) (OR b10 b11 w12)))"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.2": {name: g1, collaboration: joint}, "0.1": {name: g2, collaboration: exclusive}}
  behaviors:
    b0: {duration: 2, resources: [right_arm]}
    b1: {duration: 2}
    b2: {duration: 2, effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 3}
    m0: {kind: maintain, condition: h0, duration: 3}
    b3: {duration: 2, preconditions: ["i0"]}
    b4: {duration: 1, preconditions: ["i0"]}
    b5: {duration: 1.5, effects: ["p1"], suitability: 0.5}
    b6: {duration: 1.5, preconditions: ["!z0"], capabilities: [arm]}
    b7: {duration: 1, effects: ["p2"], resources: [body, left_arm]}
    b8: {duration: 1, preconditions: ["!z1"], resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b9: {duration: 1.5}
    b10: {duration: 0.5, preconditions: ["p2"], effects: ["p3"], resources: [left_arm], suitability: 2}
    b11: {duration: 1.5, preconditions: ["i0"], effects: ["p4"], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 0.5}
    w12: {kind: condition, condition: i1, resources: [sensor]}
robots:
  - {id: r1, capabilities: [camera, lift]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [camera, lift], speed: 2}
  - {id: r4, capabilities: [arm, camera], speed: 2, suitability: {b9: 2}}
  - {id: r5, capabilities: [camera]}
  - {id: r6, capabilities: [lift]}
world:
  predicates: {h0: true, i0: true, i1: true}
clock: {kind: virtual}
seed: 442
