# oracle_test virtual seed 1488 (generator seed 1488): behaviors of r1: runtime [b10 b14 b15 b5 b6 ], oracle [b10 b14 b4 b5 b6 b7 ]; behaviors of r2: runtime [b11 b12 b13 b14 b7 w1 ], oracle [b11 b12 b13 b14 b9 w1 w8 ]; behaviors of r3: runtime [b0 b2 b3 b4 ], oracle [b0 b2 b3 ]; behaviors of r4: runtime [b14 b9 w8 ], oracle [b14 b15 ]; rounds: runtime 25, oracle 24; 
# random scenario, seed 1488
scenario: random_1488
task:
  task: random_1488
  tree: "(AND (THEN (AND b0 w1) b2 b3 b4) (THEN (AND b5 b6) (AND b7 w8 b9) b10) (AND (THEN b11 b12) b13 (THEN b14 b15)))"
  goals: {"0.1.1": {name: g0, collaboration: joint}, "0.2.0": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 0.5, object: o0}
    w1: {kind: condition, condition: e0, object: o0}
    b2: {duration: 3, effects: ["p0"]}
    b3: {duration: 2, suitability: 3, object: o0}
    b4: {duration: 0.5, effects: ["p1"], capabilities: [lift]}
    b5: {duration: 3, object: o0}
    b6: {duration: 2, effects: ["p2"], resources: [left_arm, right_arm]}
    b7: {duration: 2, preconditions: ["e0"]}
    w8: {kind: condition, condition: e0, object: o0}
    b9: {duration: 1, effects: ["p3"], object: o0}
    b10: {duration: 3, preconditions: ["p3"], resources: [left_arm]}
    b11: {duration: 1.5, effects: ["p4"], resources: [left_arm], capabilities: [arm]}
    b12: {duration: 0.5, preconditions: ["e0"], effects: ["p5"], resources: [left_arm, right_arm]}
    b13: {duration: 1, effects: ["p6"], resources: [right_arm], capabilities: [camera]}
    b14: {duration: 0.5, preconditions: ["e0"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 4, suitability: 3, object: o0}
    b15: {duration: 1.5, preconditions: ["!z0"]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [2, 3]}
  - {id: r2, capabilities: [arm, camera]}
  - {id: r3, capabilities: [arm, camera, lift], position: [6, 4]}
  - {id: r4, capabilities: [arm, lift], position: [5, 6], speed: 0.5}
world:
  predicates: {e0: false}
  objects: {o0: [1, 1]}
events:
  - {at: 1, set: {e0: true}}
clock: {kind: virtual}
seed: 1488
