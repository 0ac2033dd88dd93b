# oracle_test virtual seed 384 (generator seed 384): makespan: runtime 11, oracle 8; rounds: runtime 13, oracle 12; 
# random scenario, seed 384
scenario: random_384
task:
  task: random_384
  tree: "(AND (WHILE (THEN (OR (THEN b0 b1) (OR b2 b3 b4 b5)) (AND b6 (THEN b7 (WHILE b8 m0)))) m1) (AND (THEN (OR b9 b10) b11) (THEN b12 b13 (THEN b14 b15)) (WHILE (AND b16 b17) m2)))"
  goals: {"0.0.0.1.1.1": {name: g0, collaboration: joint}, "0.1.2": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, effects: ["p0"], resources: [body, right_arm]}
    b1: {duration: 1, resources: [left_arm]}
    b2: {duration: 1.5, effects: ["p1"], resources: [left_arm, right_arm], capabilities: [camera], suitability: 2, object: o0}
    b3: {duration: 2, preconditions: ["i0"], effects: ["p2"]}
    b4: {duration: 3, preconditions: ["i0", "!z1"], effects: ["p3"], object: o0}
    b5: {duration: 1.5, effects: ["p4"], resources: [left_arm, right_arm], capabilities: [lift]}
    b6: {duration: 3, effects: ["p5"], resources: [left_arm], suitability: 2}
    b7: {duration: 1, resources: [body, right_arm], capabilities: [camera]}
    b8: {duration: 3, effects: ["p6"]}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm], suitability: 0.5}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [right_arm]}
    b9: {duration: 3, effects: ["!h1"], capabilities: [camera]}
    b10: {duration: 1.5, preconditions: ["!z0"], effects: ["p7"], capabilities: [camera], object: o0}
    b11: {duration: 1.5, object: o0}
    b12: {duration: 2, preconditions: ["i0"], effects: ["p8"], capabilities: [lift]}
    b13: {duration: 1, preconditions: ["p8"], effects: ["p9"], capabilities: [lift], object: o0}
    b14: {duration: 3, preconditions: ["p9"], resources: [body, right_arm]}
    b15: {duration: 2, preconditions: ["p8"], effects: ["p10"]}
    b16: {duration: 2, effects: ["p11"], capabilities: [lift], object: o0}
    b17: {duration: 3, preconditions: ["i1"], resources: [left_arm, right_arm], object: o0}
    m2: {kind: maintain, condition: h2, duration: 0.5, resources: [right_arm], capabilities: [camera, lift], suitability: 0.5, object: o0}
robots:
  - {id: r1, capabilities: [camera, lift], position: [4, 5]}
world:
  predicates: {h1: true, h2: true, i0: true, i1: true}
  objects: {o0: [4, 5]}
clock: {kind: virtual}
seed: 384
