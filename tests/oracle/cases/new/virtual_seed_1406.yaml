# oracle_test virtual seed 1406 (generator seed 1406): behaviors of r2: runtime [b0 b7 w1 ], oracle [b0 b6 b7 w1 ]; behaviors of r3: runtime [b2 b6 w4 ], oracle [b2 w10 w4 ]; behaviors of r5: runtime [w10 ], oracle []; rounds: runtime 16, oracle 14; 
# random scenario, seed 1406
scenario: random_1406
task:
  task: random_1406
  tree: "(AND (AND (THEN b0 w1) b2) (THEN (OR b3 w4 b5) (AND (THEN b6 b7 b8) b9 w10 b11)) b12)"
  behaviors:
    b0: {duration: 1, preconditions: ["i0"], resources: [right_arm], suitability: 0.5}
    w1: {kind: condition, condition: i0, resources: [sensor]}
    b2: {duration: 0.5, preconditions: ["i0"], effects: ["p0"], resources: [left_arm, right_arm], suitability: 2, object: o0}
    b3: {duration: 0.5, effects: ["p1"], resources: [left_arm], capabilities: [lift]}
    w4: {kind: condition, condition: i0, object: o0}
    b5: {duration: 2}
    b6: {duration: 2, preconditions: ["i0"], capabilities: [lift]}
    b7: {duration: 1, capabilities: [arm]}
    b8: {duration: 0.5, preconditions: ["i0", "!z2"], capabilities: [arm]}
    b9: {duration: 0.5, preconditions: ["i0", "!z0"], resources: [left_arm], object: o0}
    w10: {kind: condition, condition: i0, object: o0}
    b11: {duration: 1.5, effects: ["p2"]}
    b12: {duration: 3, preconditions: ["u3"], effects: ["p4"]}
robots:
  - {id: r1, capabilities: [arm], position: [6, 5], speed: 0.5}
  - {id: r2, capabilities: [arm, camera, lift], position: [1, 2]}
  - {id: r3, capabilities: [arm, lift]}
  - {id: r4, capabilities: [lift], position: [4, 0]}
  - {id: r5, capabilities: [arm, camera], suitability: {b7: 0.5}}
world:
  predicates: {i0: true}
  objects: {o0: [2, 0]}
clock: {kind: virtual}
seed: 1406
