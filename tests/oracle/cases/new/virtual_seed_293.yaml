# oracle_test virtual seed 293 (generator seed 293): makespan: runtime 21, oracle 20.5; behaviors of r1: runtime [b0 b1 b10 b3 b5 b6 ], oracle [b0 b1 b10 b3 b5 b6 b9 ]; behaviors of r2: runtime [b12 b4 b4 b7 b9 m0 w2 ], oracle [b12 b4 b4 b7 b8 m0 w2 ]; behaviors of r4: runtime [b11 b8 ], oracle [b11 ]; 
# random scenario, seed 293
scenario: random_293
task:
  task: random_293
  tree: "(THEN (THEN b0 b1 (AND w2 b3 b4) (THEN b5 b6 b7)) (AND (WHILE b8 m0) (THEN b4 b9)) (AND b10 b11 b12 b13))"
  goals: {"0.0.2": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["e0"], effects: ["p0"], resources: [left_arm]}
    b1: {duration: 0.5, capabilities: [lift], suitability: 0.5}
    w2: {kind: condition, condition: e0, suitability: 2, object: o0}
    b3: {duration: 1.5, effects: ["p1"]}
    b4: {duration: 1, effects: ["p2"], object: o1}
    b5: {duration: 1, effects: ["p3"]}
    b6: {duration: 2, effects: ["p4"]}
    b7: {duration: 1, resources: [right_arm], object: o0}
    b8: {duration: 1.5, suitability: 2, object: o0}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm], suitability: 0.5}
    b9: {duration: 3, effects: ["p5"], suitability: 3}
    b10: {duration: 2, preconditions: ["p2"]}
    b11: {duration: 3, object: o0}
    b12: {duration: 3, effects: ["p6"], suitability: 2, object: o0}
    b13: {duration: 2, effects: ["p7"], resources: [body, right_arm], object: o1}
robots:
  - {id: r1, capabilities: [lift], position: [2, 5]}
  - {id: r2, capabilities: [lift]}
  - {id: r3, capabilities: [arm, lift], position: [0, 0], speed: 0.5}
  - {id: r4, position: [3, 3], speed: 0.5}
world:
  predicates: {e0: false, e1: false, i0: true}
  objects: {o0: [4, 4], o1: [0, 6]}
events:
  - {at: 3, set: {e0: true}}
  - {at: 4, set: {e1: true}}
clock: {kind: virtual}
seed: 293
