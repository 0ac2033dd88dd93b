# oracle_test virtual seed 1917 (generator seed 1917): makespan: runtime 19.25, oracle 14.75; behaviors of r1: runtime [b18 m0 m1 ], oracle [b17 b18 m0 m1 ]; behaviors of r2: runtime [b1 b12 b17 b2 b3 b6 b9 m3 w13 ], oracle [b1 b12 b2 b3 b6 b9 m3 w13 ]; rounds: runtime 37, oracle 39; 
# random scenario, seed 1917
scenario: random_1917
task:
  task: random_1917
  tree: "(AND (WHILE (THEN b0 b1 b2 b3) m0) (WHILE (OR b4 b5 b6 b7) m1) (WHILE (AND (AND b8 b9) (OR b10 b11)) m2) (THEN (THEN b12 (WHILE w13 m3) b14 b15) (THEN b16 b17 b18)))"
  behaviors:
    b0: {duration: 3, preconditions: ["e1"], effects: ["p0"], capabilities: [camera], suitability: 0.5}
    b1: {duration: 2, effects: ["p1"], resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b2: {duration: 1.5, preconditions: ["!z1"], effects: ["p2"], resources: [body, left_arm]}
    b3: {duration: 0.5, collaboration: joint, min_agents: 3, max_agents: 3}
    m0: {kind: maintain, condition: h0, duration: 0.5}
    b4: {duration: 2, effects: ["p3"], resources: [right_arm]}
    b5: {duration: 0.5, effects: ["p4"], suitability: 0.5}
    b6: {duration: 1, preconditions: ["i0"], effects: ["p5"], resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b7: {duration: 1.5, preconditions: ["e1"], capabilities: [camera]}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [right_arm], capabilities: [camera, lift], suitability: 3}
    b8: {duration: 0.5, resources: [body, right_arm], capabilities: [camera], suitability: 3}
    b9: {duration: 1.5, preconditions: ["i1"], effects: ["p6"]}
    b10: {duration: 2, preconditions: ["e1"], effects: ["p7"], suitability: 0.5}
    b11: {duration: 2}
    m2: {kind: maintain, condition: h2, duration: 0.5, resources: [right_arm], suitability: 0.5}
    b12: {duration: 3, preconditions: ["i1"], effects: ["p8"], resources: [right_arm]}
    w13: {kind: condition, condition: e1, resources: [sensor]}
    m3: {kind: maintain, condition: h3, duration: 0.5, resources: [left_arm], suitability: 0.5}
    b14: {duration: 0.5, preconditions: ["i0", "!z2"]}
    b15: {duration: 1.5, preconditions: ["i1"], effects: ["p9"], resources: [body, right_arm], capabilities: [lift]}
    b16: {duration: 1.5, preconditions: ["p9"], effects: ["p10"], capabilities: [lift]}
    b17: {duration: 3, effects: ["h1"], capabilities: [camera]}
    b18: {duration: 1.5, effects: ["p11"]}
robots:
  - {id: r1, capabilities: [camera, lift], speed: 2}
  - {id: r2, capabilities: [arm, camera], speed: 0.5}
  - {id: r3, capabilities: [arm, camera, lift]}
  - {id: r4, capabilities: [camera]}
world:
  predicates: {e0: false, e1: false, i0: true, i1: true}
events:
  - {at: 2, set: {e0: true}}
  - {at: 3, set: {e1: true}}
  - {at: 3, set: {h0: false}}
clock: {kind: virtual}
seed: 1917
