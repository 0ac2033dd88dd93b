# oracle_test virtual seed 44 (generator seed 44): behaviors of r1: runtime [b2 b5 b6 b7 b8 b9 w10 w14 ], oracle [b2 b5 b6 b7 b8 b9 w10 w12 w14 ]; behaviors of r2: runtime [b11 b3 b6 w12 ], oracle [b11 b3 b6 ]; 
# random scenario, seed 44
scenario: random_44
task:
  task: random_44
  tree:
    - "(AND b0 b1 b2 b3)"
    - "(THEN (THEN b4 b5) (THEN b6 b7 b8) (AND b9 w10 (THEN b11 w12)) (OR b13 w14 b15))"
  behaviors:
    b0: {duration: 1.5, effects: ["p0"], object: o0}
    b1: {duration: 2, effects: ["p1"], object: o1}
    b2: {duration: 3, suitability: 3}
    b3: {duration: 1, failure_rate: 0.6, max_retries: 2}
    b4: {duration: 2, capabilities: [arm]}
    b5: {duration: 1.5, preconditions: ["i0"], resources: [left_arm], object: o0}
    b6: {duration: 2, collaboration: joint, min_agents: 3, max_agents: 3, failure_rate: 0.6, max_retries: 2}
    b7: {duration: 3, suitability: 2, object: o0}
    b8: {duration: 0.5, capabilities: [camera], suitability: 0.5}
    b9: {duration: 2, effects: ["p2"], resources: [left_arm, right_arm]}
    w10: {kind: condition, condition: i0, resources: [sensor], capabilities: [lift]}
    b11: {duration: 0.5, effects: ["p3"], resources: [right_arm]}
    w12: {kind: condition, condition: p3, capabilities: [lift]}
    b13: {duration: 3, preconditions: ["p3"], capabilities: [camera], object: o0, failure_rate: 0.2, max_retries: 0}
    w14: {kind: condition, condition: p3}
    b15: {duration: 1}
robots:
  - {id: r1, capabilities: [arm, camera, lift]}
  - {id: r2, capabilities: [lift], position: [3, 2], speed: 2}
  - {id: r3, capabilities: [arm, camera], position: [5, 2]}
  - {id: r4, capabilities: [arm]}
  - {id: r5, capabilities: [arm], position: [0, 1], speed: 2}
  - {id: r6, capabilities: [arm, camera], position: [1, 1], speed: 2, suitability: {b6: 0.5}}
  - {id: r7, speed: 2}
  - {id: r8, position: [6, 2], speed: 0.5}
world:
  predicates: {i0: true}
  objects: {o0: [5, 3], o1: [0, 5]}
clock: {kind: virtual}
seed: 44
