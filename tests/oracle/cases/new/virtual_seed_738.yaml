# oracle_test virtual seed 738 (generator seed 738): makespan: runtime 5, oracle 6; behaviors of r1: runtime [b0 b10 b4 b8 w2 ], oracle [b0 b4 b8 w2 ]; behaviors of r2: runtime [b1 b7 b9 ], oracle [b1 b10 b7 b9 ]; rounds: runtime 15, oracle 18; 
# random scenario, seed 738
scenario: random_738
task:
  task: random_738
  tree: "(AND (AND (AND b0 b1 w2 b3) b4) (WHILE (AND (OR b5 b6 b7) (THEN b8 b9 b10 b11)) m0))"
  behaviors:
    b0: {duration: 3, resources: [left_arm, right_arm]}
    b1: {duration: 1, effects: ["p0"], resources: [body, right_arm], capabilities: [arm], suitability: 3}
    w2: {kind: condition, condition: i0}
    b3: {duration: 1, preconditions: ["i0"], resources: [left_arm, right_arm]}
    b4: {duration: 3, resources: [right_arm], suitability: 2}
    b5: {duration: 3, preconditions: ["!z2"]}
    b6: {duration: 3, effects: ["p1"]}
    b7: {duration: 1, preconditions: ["i0"], effects: ["p2"], suitability: 3}
    b8: {duration: 3}
    b9: {duration: 0.5, capabilities: [arm]}
    b10: {duration: 2}
    b11: {duration: 3, preconditions: ["i0", "u3"], effects: ["p4"], capabilities: [camera], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm]}
robots:
  - {id: r1, speed: 2}
  - {id: r2, capabilities: [arm, camera]}
  - {id: r3, capabilities: [arm, camera], speed: 0.5, suitability: {b0: 0.5}}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 738
