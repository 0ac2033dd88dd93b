# oracle_test virtual seed 1451 (generator seed 1451): behaviors of r1: runtime [b1 b5 b9 w2 ], oracle [b0 b1 b5 b9 w2 ]; behaviors of r2: runtime [b0 b4 b5 b6 m0 ], oracle [b4 b5 b6 m0 ]; 
# random scenario, seed 1451
scenario: random_1451
task:
  task: random_1451
  tree:
    - "(AND b0 (THEN b1 (WHILE w2 m0)) (OR b3 b4) (THEN b5 b6))"
    - "(OR b7 b8 b9 (THEN b10 b11))"
  behaviors:
    b0: {duration: 0.5, preconditions: ["i0"], resources: [left_arm]}
    b1: {duration: 0.5, preconditions: ["i0"], resources: [left_arm]}
    w2: {kind: condition, condition: i0}
    m0: {kind: maintain, condition: h0, duration: 1.5}
    b3: {duration: 3, effects: ["p0"], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 2}
    b4: {duration: 0.5, capabilities: [camera]}
    b5: {duration: 1, effects: ["!h0"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [camera]}
    b6: {duration: 0.5, resources: [right_arm], capabilities: [lift]}
    b7: {duration: 3, suitability: 0.5}
    b8: {duration: 3, capabilities: [lift, camera]}
    b9: {duration: 1, suitability: 3}
    b10: {duration: 3, suitability: 0.5}
    b11: {duration: 3, preconditions: ["i0"], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 0.5}
  - {id: r2, capabilities: [arm, camera, lift], speed: 0.5}
  - {id: r3, capabilities: [camera, lift], suitability: {b9: 0.5}}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 1451
