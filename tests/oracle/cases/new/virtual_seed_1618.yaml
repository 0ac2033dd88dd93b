# oracle_test virtual seed 1618 (generator seed 1618): makespan: runtime 3.25, oracle 5.5; behaviors of r1: runtime [b1 b3 b7 b8 m0 ], oracle [b1 b3 b7 m0 m1 ]; behaviors of r2: runtime [b0 b2 b4 m1 w10 w9 ], oracle [b0 b2 b4 b8 w10 w9 ]; 
# random scenario, seed 1618
scenario: random_1618
task:
  task: random_1618
  tree: "(AND b0 (AND (WHILE b1 m0) b2 b3) (AND (OR b4 b5 b6) b7 (WHILE b8 m1) (WHILE w9 w10)))"
  behaviors:
    b0: {duration: 2, preconditions: ["i0"], object: o2}
    b1: {duration: 2, effects: ["p0"]}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm], suitability: 2}
    b2: {duration: 2, resources: [left_arm], object: o1}
    b3: {duration: 1, preconditions: ["i0"], effects: ["p1"], capabilities: [camera]}
    b4: {duration: 0.5, preconditions: ["i0"], effects: ["p2"], resources: [body, right_arm]}
    b5: {duration: 2, suitability: 0.5}
    b6: {duration: 1.5, preconditions: ["i0"], effects: ["p3"]}
    b7: {duration: 0.5, resources: [left_arm, right_arm], capabilities: [camera], object: o2}
    b8: {duration: 1.5, preconditions: ["i0"], effects: ["p4"], suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 3, object: o2}
    w9: {kind: condition, condition: i0, object: o0}
    w10: {kind: condition, condition: i0}
robots:
  - {id: r1, capabilities: [camera], position: [5, 0], speed: 2}
  - {id: r2, position: [5, 0]}
world:
  predicates: {h1: true, i0: true}
  objects: {o0: [6, 2], o1: [0, 4], o2: [1, 3]}
events:
  - {at: 2, set: {h1: false}}
clock: {kind: virtual}
seed: 1618
