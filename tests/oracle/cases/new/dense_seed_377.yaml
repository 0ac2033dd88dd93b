# oracle_test dense seed 377 (generator seed 2000377): behaviors of r1: runtime [m1 w9 ], oracle [m1 ]; behaviors of r2: runtime [b4 ], oracle [b4 w9 ]; 
# random scenario, seed 2000377
scenario: random_2000377
task:
  task: random_2000377
  tree: "(THEN (OR (THEN (WHILE b0 m0) (THEN b1 b2)) (OR b3 b4) (THEN b5 b6 b7 w8)) (WHILE w9 m1))"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.0": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 0.5, preconditions: ["e0"], effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 3, suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm], capabilities: [camera], suitability: 3}
    b1: {duration: 0.5, preconditions: ["i1"], effects: ["p1"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b2: {duration: 1.5, effects: ["h0"]}
    b3: {duration: 3, preconditions: ["i1"], effects: ["!h0"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 2}
    b4: {duration: 1, effects: ["p2", "!h0"]}
    b5: {duration: 3, resources: [left_arm]}
    b6: {duration: 1, effects: ["h0"], resources: [left_arm, right_arm]}
    b7: {duration: 0.5, resources: [body, right_arm], suitability: 2}
    w8: {kind: condition, condition: h0, resources: [sensor]}
    w9: {kind: condition, condition: i0, resources: [sensor]}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm], suitability: 3}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 2, suitability: {b4: 0.5}}
  - {id: r2, capabilities: [arm, lift], position: [6, 2]}
  - {id: r3, position: [1, 4], speed: 0.5}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 2000377
