# oracle_test virtual seed 1444 (generator seed 1444): makespan: runtime 24, oracle 26; behaviors of r1: runtime [b0 b1 b11 b12 b13 b2 b3 b4 b5 b9 m0 w6 ], oracle [b0 b1 b11 b12 b13 b2 b3 b4 b5 b8 m0 w6 ]; rounds: runtime 19, oracle 21; 
# random scenario, seed 1444
scenario: random_1444
task:
  task: random_1444
  tree: "(AND (THEN (WHILE b0 m0) (AND b1 b2 b3 b4)) (THEN (AND b5 w6) (OR b7 b8 b9 b10)) b11 (THEN b12 b13))"
  goals: {"0.1": {name: g0, collaboration: exclusive}, "0.1.0": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 3, preconditions: ["i0"]}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm]}
    b1: {duration: 0.5, resources: [body, right_arm]}
    b2: {duration: 0.5, resources: [body, left_arm]}
    b3: {duration: 2, effects: ["p0"], resources: [body, left_arm], capabilities: [camera]}
    b4: {duration: 1.5, capabilities: [camera]}
    b5: {duration: 1.5, preconditions: ["i0"], effects: ["p1"], capabilities: [camera]}
    w6: {kind: condition, condition: i0}
    b7: {duration: 1.5, capabilities: [camera]}
    b8: {duration: 1}
    b9: {duration: 2, resources: [left_arm]}
    b10: {duration: 1, preconditions: ["p1"], capabilities: [camera], suitability: 0.5}
    b11: {duration: 1, effects: ["!h0"], resources: [body, right_arm]}
    b12: {duration: 1.5, preconditions: ["i0"], effects: ["p2"], capabilities: [camera], suitability: 0.5}
    b13: {duration: 0.5}
robots:
  - {id: r1, capabilities: [camera], speed: 0.5}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 1444
