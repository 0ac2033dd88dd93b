# oracle_test virtual seed 48 (generator seed 48): behaviors of r1: runtime [b0 b1 b13 b2 b4 b4 b5 b9 ], oracle [b0 b1 b13 b4 b4 b5 ]; behaviors of r2: runtime [b0 b13 w10 ], oracle [b0 b13 b2 w10 ]; behaviors of r5: runtime [b11 b13 ], oracle [b11 b13 b9 ]; rounds: runtime 21, oracle 20; 
# random scenario, seed 48
scenario: random_48
task:
  task: random_48
  tree:
    - "b0"
    - "(AND (AND (THEN (THEN b1 b2) (THEN b3 b4)) (OR b5 b6 b7)) (WHILE (THEN b8 b9 w10 b4) b11) (THEN b12 b13))"
  behaviors:
    b0: {duration: 3, collaboration: joint, min_agents: 3, max_agents: 3, suitability: 3}
    b1: {duration: 1, preconditions: ["e0"], capabilities: [lift]}
    b2: {duration: 0.5, capabilities: [lift], suitability: 3, object: o1}
    b3: {duration: 2, resources: [body, right_arm], object: o2}
    b4: {duration: 1.5, capabilities: [camera]}
    b5: {duration: 2, effects: ["p0"], resources: [left_arm], suitability: 2}
    b6: {duration: 0.5, preconditions: ["e0"], effects: ["p1"]}
    b7: {duration: 3, preconditions: ["e0"], object: o1}
    b8: {duration: 1.5, preconditions: ["e0"], effects: ["p2"], resources: [right_arm]}
    b9: {duration: 3, preconditions: ["p2"], capabilities: [arm]}
    w10: {kind: condition, condition: e0, capabilities: [lift], object: o1}
    b11: {duration: 3, preconditions: ["e0"], resources: [body, left_arm]}
    b12: {duration: 2}
    b13: {duration: 2, effects: ["p3"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [lift]}
robots:
  - {id: r1, capabilities: [arm, camera, lift], position: [6, 0]}
  - {id: r2, capabilities: [lift], position: [1, 1], speed: 0.5, suitability: {b7: 0.5}}
  - {id: r3, position: [3, 0], speed: 0.5}
  - {id: r4, position: [1, 4]}
  - {id: r5, capabilities: [arm, camera, lift], position: [6, 5], suitability: {b11: 2}}
world:
  predicates: {e0: false}
  objects: {o0: [1, 6], o1: [2, 3], o2: [5, 4]}
events:
  - {at: 2, set: {e0: true}}
clock: {kind: virtual}
seed: 48
