# oracle_test virtual seed 1609 (generator seed 1609): behaviors of r1: runtime [b12 b15 b16 b3 b8 b9 w0 w4 ], oracle [b12 b15 b16 b3 b8 b9 w0 w14 w4 ]; behaviors of r2: runtime [b1 b10 b13 b5 b7 w11 w14 ], oracle [b1 b10 b13 b5 b7 w11 ]; rounds: runtime 23, oracle 26; 
# random scenario, seed 1609
scenario: random_1609
task:
  task: random_1609
  tree: "(THEN (THEN (THEN w0 b1) (AND b2 b3 w4 b5) (OR b6 b7)) (THEN (AND b8 b9) b10 w11) (THEN (AND b12 b13 w14) (THEN b15 b16)))"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: i0}
    b1: {duration: 3, resources: [body, left_arm], suitability: 0.5, object: o1}
    b2: {duration: 0.5, effects: ["p0"], resources: [body, right_arm], object: o1}
    b3: {duration: 3, effects: ["p1"], resources: [right_arm], capabilities: [camera]}
    w4: {kind: condition, condition: i0, object: o0}
    b5: {duration: 0.5, resources: [left_arm, right_arm], capabilities: [arm]}
    b6: {duration: 0.5, preconditions: ["p1", "u2"], effects: ["p3"], resources: [right_arm]}
    b7: {duration: 1.5, effects: ["p4"], capabilities: [arm], suitability: 3, object: o2}
    b8: {duration: 1, preconditions: ["i0"], capabilities: [lift], object: o1}
    b9: {duration: 0.5, preconditions: ["p0"], effects: ["p5"], resources: [left_arm, right_arm], suitability: 2}
    b10: {duration: 3, effects: ["p6"], capabilities: [arm]}
    w11: {kind: condition, condition: p5, resources: [sensor], capabilities: [lift], object: o1}
    b12: {duration: 3, capabilities: [camera, lift]}
    b13: {duration: 2, capabilities: [arm], object: o2}
    w14: {kind: condition, condition: p6, resources: [sensor]}
    b15: {duration: 1.5, resources: [body, left_arm]}
    b16: {duration: 3, resources: [body, left_arm]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [1, 2], speed: 2}
  - {id: r2, capabilities: [arm, lift], speed: 0.5, suitability: {b13: 2}}
  - {id: r3, capabilities: [arm, camera], position: [4, 1], speed: 2}
  - {id: r4, capabilities: [arm, camera, lift], position: [2, 3], speed: 2}
  - {id: r5, capabilities: [arm], position: [5, 1], speed: 2}
world:
  predicates: {i0: true}
  objects: {o0: [0, 1], o1: [1, 3], o2: [3, 4]}
clock: {kind: virtual}
seed: 1609
