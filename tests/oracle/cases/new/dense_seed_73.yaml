# oracle_test dense seed 73 (generator seed 2000073): behaviors of r3: runtime [b2 b6 b9 ], oracle [b2 b3 b6 b9 ]; behaviors of r5: runtime [b3 ], oracle []; 
# random scenario, seed 2000073
scenario: random_2000073
task:
  task: random_2000073
  tree:
    - "(WHILE (THEN (THEN (OR w0 b1) (THEN b2 b3)) (OR b4 b5 b6 b7) (THEN b8 b9 w10 b11) (THEN b12 b13)) m0)"
    - "b14"
  goals: {"0.0.0.1": {name: g0, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: i0, resources: [sensor]}
    b1: {duration: 1, resources: [right_arm], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [arm], suitability: 0.5}
    b2: {duration: 1, effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 3}
    b3: {duration: 0.5, resources: [left_arm, right_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    b4: {duration: 1.5, preconditions: ["i0"], resources: [left_arm], capabilities: [lift]}
    b5: {duration: 3, effects: ["p1"]}
    b6: {duration: 2, preconditions: ["p0"], effects: ["p2"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 3, max_agents: 4, suitability: 3}
    b7: {duration: 1, preconditions: ["p0"], resources: [right_arm], capabilities: [lift]}
    b8: {duration: 3}
    b9: {duration: 0.5, collaboration: joint, min_agents: 2, max_agents: 3, suitability: 3}
    w10: {kind: condition, condition: p0, resources: [sensor], suitability: 0.5}
    b11: {duration: 1.5, preconditions: ["p0"], resources: [left_arm, right_arm]}
    b12: {duration: 1, preconditions: ["p0"], effects: ["p3"], suitability: 2}
    b13: {duration: 0.5, effects: ["p4"], resources: [body, left_arm], capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 2, suitability: 0.5}
    b14: {duration: 1.5, preconditions: ["i0"], capabilities: [lift], suitability: 3}
robots:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3}
  - {id: r4, capabilities: [arm, camera, lift]}
  - {id: r5, capabilities: [camera, lift], speed: 0.5}
  - {id: r6, capabilities: [lift]}
  - {id: r7}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 2000073
