# oracle_test virtual seed 740 (generator seed 740): makespan: runtime 40, oracle 37; rounds: runtime 29, oracle 28; 
# random scenario, seed 740
scenario: random_740
task:
  task: random_740
  tree: "(THEN b0 (AND (AND b0 b1 b2 b3) (WHILE (THEN b4 b5) b6)) (WHILE (AND (AND b7 b8) (OR b9 b10) (OR b11 b12) (THEN b13 b14)) m0))"
  behaviors:
    b0: {duration: 1, effects: ["p0"], capabilities: [camera]}
    b1: {duration: 2, effects: ["p1"]}
    b2: {duration: 0.5, preconditions: ["e0"], effects: ["p2"], capabilities: [lift, camera]}
    b3: {duration: 2, preconditions: ["e0"]}
    b4: {duration: 1, capabilities: [camera, lift]}
    b5: {duration: 3, resources: [left_arm], suitability: 3}
    b6: {duration: 1.5, effects: ["p3"]}
    b7: {duration: 2, resources: [left_arm, right_arm], capabilities: [camera], suitability: 2}
    b8: {duration: 1, effects: ["p4"], resources: [right_arm], capabilities: [lift, camera]}
    b9: {duration: 1.5, preconditions: ["e0"], resources: [body, right_arm]}
    b10: {duration: 0.5, preconditions: ["p1"], resources: [body, right_arm], capabilities: [lift, camera]}
    b11: {duration: 1.5, effects: ["p5"], resources: [right_arm], capabilities: [camera], suitability: 0.5}
    b12: {duration: 2, preconditions: ["p2"], effects: ["p6"], resources: [right_arm], capabilities: [lift], suitability: 3}
    b13: {duration: 2, resources: [right_arm], capabilities: [lift, camera]}
    b14: {duration: 1.5, effects: ["p7"], resources: [body, left_arm], capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 1}
robots:
  - {id: r1, capabilities: [camera, lift], position: [6, 1], speed: 0.5, suitability: {b8: 2}}
world:
  predicates: {e0: false, h0: true, i0: true}
events:
  - {at: 1, set: {h0: false}}
  - {at: 3, set: {e0: true}}
clock: {kind: virtual}
seed: 740
