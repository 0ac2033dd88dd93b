# oracle_test virtual seed 1709 (generator seed 1709): makespan: runtime 8, oracle 8.75; behaviors of r1: runtime [b10 b11 b12 b14 b15 b3 ], oracle [b10 b11 b12 b13 b15 b2 b3 ]; behaviors of r2: runtime [b0 b15 m0 m3 ], oracle [b0 b11 b14 b15 m3 ]; behaviors of r3: runtime [b11 b12 b13 b15 b2 b5 b6 b7 b7 m1 w1 w4 ], oracle [b11 b12 b15 b5 b6 b7 b7 m0 m1 w1 w4 ]; rounds: runtime 28, oracle 31; 
# random scenario, seed 1709
scenario: random_1709
task:
  task: random_1709
  tree: "(AND (THEN b0 w1 (WHILE b2 m0)) (AND (THEN b3 w4) (WHILE (THEN b5 b6 b7) m1)) (THEN (OR b8 (WHILE b9 m2) b10) (THEN b11 b12 b13)) (WHILE (AND b14 b7 b15) m3))"
  goals: {"0.2.0.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1, resources: [right_arm]}
    w1: {kind: condition, condition: e0, resources: [sensor], capabilities: [lift]}
    b2: {duration: 0.5, preconditions: ["e0"]}
    m0: {kind: maintain, condition: h0, duration: 2}
    b3: {duration: 2, effects: ["p0"], resources: [left_arm, right_arm], capabilities: [arm], suitability: 3}
    w4: {kind: condition, condition: p0, resources: [sensor]}
    b5: {duration: 1.5, effects: ["p1"]}
    b6: {duration: 1.5, preconditions: ["p1"], capabilities: [lift]}
    b7: {duration: 1, effects: ["p2"], capabilities: [lift]}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [left_arm], capabilities: [arm]}
    b8: {duration: 1, resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b9: {duration: 2, preconditions: ["e0", "u3"], effects: ["p4"], collaboration: joint, min_agents: 3, max_agents: 3}
    m2: {kind: maintain, condition: h2, duration: 1, capabilities: [camera]}
    b10: {duration: 0.5, effects: ["!h0"]}
    b11: {duration: 1, effects: ["p5", "!h2"], resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b12: {duration: 1, preconditions: ["e0"], effects: ["p6"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b13: {duration: 1, preconditions: ["e1"], suitability: 0.5}
    b14: {duration: 2, preconditions: ["e0", "!z2"], capabilities: [arm]}
    b15: {duration: 1.5, effects: ["p7"], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 0.5}
    m3: {kind: maintain, condition: h3, duration: 3, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm], speed: 2}
  - {id: r2, capabilities: [arm, camera]}
  - {id: r3, capabilities: [arm, lift], suitability: {m0: 2}}
world:
  predicates: {e0: false, e1: false, h2: true, h3: true}
events:
  - {at: 2.5, set: {h1: true}}
  - {at: 4, set: {e0: true}}
  - {at: 5, set: {e1: true}}
clock: {kind: virtual}
seed: 1709
