# oracle_test virtual seed 832 (generator seed 832): behaviors of r1: runtime [b3 b5 m1 ], oracle [b0 b3 m1 ]; behaviors of r2: runtime [b0 m0 w4 ], oracle [b5 m0 w4 ]; rounds: runtime 12, oracle 13; 
# random scenario, seed 832
scenario: random_832
task:
  task: random_832
  tree: "(WHILE (AND (OR b0 b1 b2) (THEN b3 (WHILE w4 m0) b5)) m1)"
  behaviors:
    b0: {duration: 1, preconditions: ["e0"]}
    b1: {duration: 1.5, preconditions: ["e0"], resources: [left_arm, right_arm], capabilities: [arm]}
    b2: {duration: 2, preconditions: ["e0"], effects: ["p0"]}
    b3: {duration: 1, preconditions: ["i0"], effects: ["p1"], resources: [body, right_arm]}
    w4: {kind: condition, condition: i0, resources: [sensor], capabilities: [camera]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], suitability: 2}
    b5: {duration: 1.5, effects: ["p2"]}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm, lift], suitability: {w4: 2}}
  - {id: r2, capabilities: [camera, lift]}
  - {id: r3}
world:
  predicates: {e0: false, i0: true}
events:
  - {at: 3, set: {e0: true}}
clock: {kind: virtual}
seed: 832
