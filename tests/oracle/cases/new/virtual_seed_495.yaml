# oracle_test virtual seed 495 (generator seed 495): behaviors of r1: runtime [b0 b1 b11 b12 b14 b5 b6 b9 m0 m1 w13 w8 ], oracle [b0 b1 b11 b12 b16 b5 b6 b9 m0 m1 w8 ]; behaviors of r2: runtime [b11 b16 b3 b7 ], oracle [b11 b14 b3 b7 w13 ]; rounds: runtime 28, oracle 27; 
# random scenario, seed 495
scenario: random_495
task:
  task: random_495
  tree: "(THEN (AND (THEN b0 b1 b2) (OR b3 b4)) (WHILE (THEN (THEN b5 b6 b7 w8) (OR b9 b10) b11) m0) (AND (THEN b12 w13 b14) (WHILE (AND b15 b16) m1)))"
  behaviors:
    b0: {duration: 1.5, suitability: 2}
    b1: {duration: 1, effects: ["p0"]}
    b2: {duration: 1.5, effects: ["p1"], capabilities: [camera]}
    b3: {duration: 2, suitability: 3}
    b4: {duration: 1, effects: ["p2"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3}
    b5: {duration: 1, resources: [left_arm], capabilities: [arm]}
    b6: {duration: 1, preconditions: ["p0"], effects: ["p3"]}
    b7: {duration: 1.5, preconditions: ["p0"], effects: ["p4"], resources: [body, right_arm], suitability: 0.5}
    w8: {kind: condition, condition: p0, resources: [sensor]}
    b9: {duration: 0.5}
    b10: {duration: 0.5, resources: [body, right_arm]}
    b11: {duration: 0.5, effects: ["p5"], collaboration: joint, min_agents: 4, max_agents: 4}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [right_arm], capabilities: [lift]}
    b12: {duration: 1.5, effects: ["p6"], resources: [right_arm], capabilities: [lift], suitability: 0.5}
    w13: {kind: condition, condition: p1}
    b14: {duration: 2, preconditions: ["p3"], effects: ["!h0"], capabilities: [lift], suitability: 3}
    b15: {duration: 1, effects: ["!h0"]}
    b16: {duration: 2, effects: ["p7", "h0"]}
    m1: {kind: maintain, condition: h1, duration: 1.5, resources: [left_arm], suitability: 2}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [lift]}
  - {id: r3, capabilities: [arm], speed: 0.5}
  - {id: r4, capabilities: [arm, camera, lift]}
  - {id: r5, capabilities: [camera, lift]}
  - {id: r6, capabilities: [lift], speed: 2}
  - {id: r7, capabilities: [arm, lift], speed: 0.5}
world:
  predicates: {i0: true}
events:
  - {at: 2, set: {h0: false}}
clock: {kind: virtual}
seed: 495
