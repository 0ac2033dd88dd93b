# oracle_test dense seed 360 (generator seed 2000360): behaviors of r5: runtime [b3 b8 b9 ], oracle [b3 b8 ]; behaviors of r8: runtime [], oracle [b9 ]; 
# random scenario, seed 2000360
scenario: random_2000360
task:
  task: random_2000360
  tree: "(AND (THEN b0 b0 b1 w2) (WHILE (WHILE (THEN b3 w4) m0) m1) w5 (WHILE (THEN b6 b7 b8 b9) m2))"
  behaviors:
    b0: {duration: 1.5, effects: ["p0"], resources: [right_arm], capabilities: [arm]}
    b1: {duration: 1, preconditions: ["p0"], resources: [left_arm, right_arm], capabilities: [camera]}
    w2: {kind: condition, condition: p0, suitability: 0.5}
    b3: {duration: 2, resources: [right_arm], capabilities: [lift, camera]}
    w4: {kind: condition, condition: i0, resources: [sensor]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [camera], suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 2, suitability: 3, object: o0}
    w5: {kind: condition, condition: i0, resources: [sensor], suitability: 0.5}
    b6: {duration: 2, preconditions: ["i0"], resources: [body, right_arm], object: o0}
    b7: {duration: 1, resources: [body, left_arm], suitability: 3, object: o0}
    b8: {duration: 2, preconditions: ["!z1"], effects: ["p1"], collaboration: joint, min_agents: 3, max_agents: 4, suitability: 2}
    b9: {duration: 2, preconditions: ["i1"], effects: ["p2"], resources: [left_arm], collaboration: joint, min_agents: 3, max_agents: 3, object: o0}
    m2: {kind: maintain, condition: h2, duration: 3, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [camera], position: [1, 1]}
  - {id: r2, capabilities: [camera], position: [1, 6], speed: 0.5}
  - {id: r3, capabilities: [camera], position: [3, 1], speed: 2}
  - {id: r4, capabilities: [lift], position: [0, 3], speed: 2}
  - {id: r5, capabilities: [camera, lift], position: [1, 5]}
  - {id: r6, capabilities: [arm, lift], position: [3, 4], speed: 0.5}
  - {id: r7, capabilities: [arm], position: [3, 4], speed: 0.5}
  - {id: r8, capabilities: [camera, lift], position: [2, 4]}
world:
  predicates: {h2: true, i0: true, i1: true}
  objects: {o0: [1, 0]}
events:
  - {at: 0.5, set: {h1: true}}
clock: {kind: virtual}
seed: 2000360
