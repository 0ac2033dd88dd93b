# oracle_test virtual seed 400 (generator seed 400): behaviors of r1: runtime [b10 b11 b5 b6 b8 m1 ], oracle [b10 b11 b5 b8 m1 ]; behaviors of r3: runtime [b0 b1 b10 b13 ], oracle [b0 b1 b10 b13 b6 ]; 
# random scenario, seed 400
scenario: random_400
task:
  task: random_400
  tree: "(AND (THEN b0 (OR b1 b2 b3)) (WHILE (THEN b4 b5 b6 b7) m0) (AND (WHILE b8 m1) (THEN b9 b10)) (THEN b11 b12 b13))"
  behaviors:
    b0: {duration: 2, effects: ["p0"], resources: [body, right_arm], capabilities: [lift]}
    b1: {duration: 1, effects: ["p1"]}
    b2: {duration: 1, preconditions: ["!z0"], resources: [body, left_arm]}
    b3: {duration: 2, effects: ["p2"], capabilities: [arm]}
    b4: {duration: 2, preconditions: ["i0"], capabilities: [lift]}
    b5: {duration: 1}
    b6: {duration: 2, effects: ["p3"], resources: [right_arm]}
    b7: {duration: 1.5, collaboration: joint, min_agents: 3, max_agents: 3}
    m0: {kind: maintain, condition: h0, duration: 1, capabilities: [arm]}
    b8: {duration: 1.5, effects: ["p4"], resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    m1: {kind: maintain, condition: h1, duration: 3}
    b9: {duration: 1.5, effects: ["!h0"], capabilities: [arm]}
    b10: {duration: 2, resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b11: {duration: 0.5, capabilities: [arm]}
    b12: {duration: 3, effects: ["p5", "!h0"], capabilities: [lift]}
    b13: {duration: 0.5, resources: [right_arm], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3, capabilities: [arm, lift]}
world:
  predicates: {i0: true}
events:
  - {at: 8, set: {h1: false}}
clock: {kind: virtual}
seed: 400
