# oracle_test virtual seed 356 (generator seed 356): makespan: runtime 20, oracle 12; behaviors of r1: runtime [b11 b12 b14 b15 ], oracle [b12 b14 ]; rounds: runtime 11, oracle 7; 
# random scenario, seed 356
scenario: random_356
task:
  task: random_356
  tree: "(OR (WHILE (AND (OR b0 b1) b2 (WHILE (OR b3 b4 b5 b6) m0) b7) b8) (AND (WHILE b9 b10) (AND b11 (OR b12 b13) b14 b15) (WHILE (THEN b16 b17 w18) m1)))"
  behaviors:
    b0: {duration: 2, preconditions: ["i0", "!z0"]}
    b1: {duration: 1.5, suitability: 0.5}
    b2: {duration: 0.5, resources: [left_arm], capabilities: [camera, arm]}
    b3: {duration: 1}
    b4: {duration: 2, capabilities: [arm]}
    b5: {duration: 3, effects: ["p0"]}
    b6: {duration: 0.5, resources: [right_arm]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm], capabilities: [arm]}
    b7: {duration: 0.5, preconditions: ["!z1"], effects: ["p1"], capabilities: [camera]}
    b8: {duration: 1.5, effects: ["p2"], capabilities: [arm], suitability: 0.5}
    b9: {duration: 3, resources: [body, left_arm], capabilities: [camera, arm]}
    b10: {duration: 0.5, preconditions: ["i0"], effects: ["p3"], capabilities: [camera], suitability: 0.5}
    b11: {duration: 2, preconditions: ["!z2"], effects: ["p4"]}
    b12: {duration: 1.5, resources: [left_arm], suitability: 3}
    b13: {duration: 1, preconditions: ["i0"], effects: ["p5"]}
    b14: {duration: 3, capabilities: [camera]}
    b15: {duration: 2, capabilities: [arm]}
    b16: {duration: 1, effects: ["p6"], resources: [body, left_arm], capabilities: [camera]}
    b17: {duration: 1.5, preconditions: ["!z2"], capabilities: [camera]}
    w18: {kind: condition, condition: p6, suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 3}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 0.5}
world:
  predicates: {i0: true}
events:
  - {at: 5, set: {h0: false}}
clock: {kind: virtual}
seed: 356
