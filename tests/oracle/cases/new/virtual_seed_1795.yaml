# oracle_test virtual seed 1795 (generator seed 1795): behaviors of r1: runtime [m3 ], oracle [m2 m3 ]; behaviors of r2: runtime [b2 b4 b9 m2 w5 ], oracle [b2 b4 b9 w5 ]; 
# random scenario, seed 1795
scenario: random_1795
task:
  task: random_1795
  tree: "(WHILE (AND (OR b0 (WHILE b1 m0) b2 (WHILE b3 m1)) (THEN b4 (WHILE (OR w5 b6 b7 b8) m2) (OR b9 b10 w11))) m3)"
  behaviors:
    b0: {duration: 3, resources: [body, right_arm]}
    b1: {duration: 2, resources: [right_arm], capabilities: [camera]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
    b2: {duration: 0.5, effects: ["p0"], suitability: 3}
    b3: {duration: 3, effects: ["p1"]}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm]}
    b4: {duration: 2}
    w5: {kind: condition, condition: i1, resources: [sensor], capabilities: [camera]}
    b6: {duration: 1, preconditions: ["i0"], effects: ["p2"], resources: [left_arm, right_arm]}
    b7: {duration: 1, capabilities: [arm]}
    b8: {duration: 3, preconditions: ["i1"], capabilities: [arm], suitability: 3}
    m2: {kind: maintain, condition: h2, duration: 0.5, resources: [left_arm], suitability: 0.5}
    b9: {duration: 2, suitability: 3}
    b10: {duration: 1, preconditions: ["i1"], resources: [left_arm, right_arm], capabilities: [camera]}
    w11: {kind: condition, condition: i1}
    m3: {kind: maintain, condition: h3, duration: 1, suitability: 3}
robots:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [camera]}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 0.5, set: {e0: true}}
  - {at: 8, set: {h2: false}}
clock: {kind: virtual}
seed: 1795
