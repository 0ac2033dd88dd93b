# oracle_test virtual seed 197 (generator seed 197): makespan: runtime 9, oracle 10.5; behaviors of r1: runtime [b2 b3 b4 b4 b6 b7 b8 ], oracle [b11 b13 b2 b3 b4 b4 b6 b7 b8 ]; rounds: runtime 14, oracle 20; 
# random scenario, seed 197
scenario: random_197
task:
  task: random_197
  tree: "(AND (AND (OR b0 w1 b2) b3 b4 (AND b5 b6)) (AND (OR (AND b7 b8) b9) (OR b10 b4)) (THEN b11 (OR b12 b13)))"
  goals: {"0": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, preconditions: ["i1"], effects: ["p0"], capabilities: [arm], suitability: 2}
    w1: {kind: condition, condition: e0}
    b2: {duration: 2, preconditions: ["!z2"], effects: ["p1"], resources: [left_arm], capabilities: [arm]}
    b3: {duration: 3, preconditions: ["!z1"], resources: [body, right_arm], capabilities: [lift]}
    b4: {duration: 1.5}
    b5: {duration: 1, preconditions: ["i1"]}
    b6: {duration: 2, object: o1}
    b7: {duration: 1, preconditions: ["e0"], capabilities: [arm], object: o2}
    b8: {duration: 3, effects: ["p2"], resources: [left_arm], capabilities: [arm]}
    b9: {duration: 1, preconditions: ["i0"], resources: [body, left_arm]}
    b10: {duration: 3}
    b11: {duration: 1, preconditions: ["i0"], effects: ["p3"], capabilities: [lift], suitability: 0.5, object: o1}
    b12: {duration: 2, effects: ["p4"]}
    b13: {duration: 0.5, preconditions: ["e0"], resources: [body, left_arm], object: o1}
robots:
  - {id: r1, capabilities: [arm, lift], suitability: {b5: 0.5}}
  - {id: r2, capabilities: [camera], position: [2, 3], speed: 0.5}
  - {id: r3, capabilities: [camera, lift], position: [6, 6]}
  - {id: r4, capabilities: [arm, lift], speed: 2}
  - {id: r5, capabilities: [arm], position: [2, 1], speed: 0.5}
world:
  predicates: {e0: false, i0: true, i1: true}
  objects: {o0: [3, 6], o1: [1, 1], o2: [6, 2]}
events:
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 197
