# oracle_test virtual seed 73 (generator seed 73): makespan: runtime 11, oracle 10; behaviors of r1: runtime [b10 b11 b13 b6 b7 b9 m0 m1 ], oracle [b10 b11 b13 b6 b9 m0 m1 ]; rounds: runtime 20, oracle 18; 
# random scenario, seed 73
scenario: random_73
task:
  task: random_73
  tree: "(WHILE (AND (THEN (THEN b0 b1 b0) (AND (OR b2 b3) (THEN b4 b5))) (THEN b6 (THEN b7 b8)) (AND (AND b9 b10) (AND b11 b12) (WHILE b13 m0))) m1)"
  goals: {"0.0.2.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1, capabilities: [lift, arm], object: o1, failure_rate: 0.6, max_retries: 1}
    b1: {duration: 1.5, preconditions: ["i0"], capabilities: [lift, arm], object: o1}
    b2: {duration: 2, resources: [body, left_arm], object: o0}
    b3: {duration: 0.5, effects: ["p0"], resources: [right_arm], capabilities: [lift], suitability: 3, object: o1}
    b4: {duration: 1, resources: [body, right_arm], capabilities: [lift], suitability: 0.5}
    b5: {duration: 3, effects: ["p1"], resources: [body, right_arm], capabilities: [arm], suitability: 2, object: o0}
    b6: {duration: 1, resources: [right_arm], capabilities: [arm]}
    b7: {duration: 1, effects: ["p2"], object: o1}
    b8: {duration: 1, resources: [body, left_arm], object: o0}
    b9: {duration: 2, preconditions: ["e1"], capabilities: [lift]}
    b10: {duration: 2, effects: ["p3"]}
    b11: {duration: 2, preconditions: ["e1"], capabilities: [lift]}
    b12: {duration: 3, effects: ["p4"], resources: [left_arm], capabilities: [arm, lift]}
    b13: {duration: 1, preconditions: ["i0"], suitability: 2, failure_rate: 0.6, max_retries: 2}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [right_arm], capabilities: [lift]}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm], capabilities: [arm], suitability: 2}
robots:
  - {id: r1, capabilities: [arm, lift], position: [5, 0]}
world:
  predicates: {e0: false, e1: false, i0: true}
  objects: {o0: [2, 1], o1: [1, 2]}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 1, set: {e0: true}}
clock: {kind: virtual}
seed: 73
