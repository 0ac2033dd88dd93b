# oracle_test virtual seed 1993 (generator seed 1993): behaviors of r1: runtime [b10 b12 b2 b8 m0 ], oracle [b10 b12 b2 b6 b8 m0 ]; behaviors of r2: runtime [b10 b11 b6 b7 b9 ], oracle [b10 b11 b7 b9 ]; 
# random scenario, seed 1993
scenario: random_1993
task:
  task: random_1993
  tree: "(THEN (OR b0 b1 (WHILE b2 m0) (WHILE (WHILE (THEN b3 b4) m1) b5)) (AND (THEN b6 b7) (AND b8 b9 b10 b11)) (OR b12 (WHILE b13 m2) b14 (AND b15 b16)))"
  goals: {"0.0.3.0": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, preconditions: ["e1"], effects: ["p0"], resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b1: {duration: 1, preconditions: ["e1"], effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2}
    b2: {duration: 0.5, preconditions: ["e0"], effects: ["p2"]}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm], capabilities: [camera]}
    b3: {duration: 1.5, effects: ["!h0"], suitability: 0.5}
    b4: {duration: 1.5, resources: [right_arm]}
    m1: {kind: maintain, condition: h1, duration: 1.5}
    b5: {duration: 1, preconditions: ["e1"], resources: [body, right_arm], capabilities: [camera], suitability: 0.5}
    b6: {duration: 0.5, preconditions: ["e1"], resources: [left_arm, right_arm]}
    b7: {duration: 3, preconditions: ["e1"], effects: ["!h0"], capabilities: [arm]}
    b8: {duration: 3, effects: ["p3"]}
    b9: {duration: 2}
    b10: {duration: 2, effects: ["p4"], resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 2}
    b11: {duration: 0.5}
    b12: {duration: 1.5, resources: [body, right_arm], suitability: 3}
    b13: {duration: 1, capabilities: [camera]}
    m2: {kind: maintain, condition: h2, duration: 1.5, resources: [left_arm], suitability: 3}
    b14: {duration: 1.5, suitability: 3}
    b15: {duration: 1.5, preconditions: ["p3"]}
    b16: {duration: 1, effects: ["p5"], resources: [body, right_arm]}
robots:
  - {id: r1, capabilities: [camera], suitability: {b14: 2}}
  - {id: r2, capabilities: [arm, lift]}
world:
  predicates: {e0: false, e1: false, h0: true}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 2, set: {h1: false}}
  - {at: 2, set: {h2: false}}
  - {at: 5, set: {e0: true}}
  - {at: 5, set: {h0: false}}
clock: {kind: virtual}
seed: 1993
