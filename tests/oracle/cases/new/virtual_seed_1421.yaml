# oracle_test virtual seed 1421 (generator seed 1421): behaviors of r1: runtime [b0 b11 b3 b5 b6 m0 w14 ], oracle [b0 b11 b3 b5 m0 w14 ]; behaviors of r2: runtime [b12 b13 b4 b5 ], oracle [b12 b13 b4 b5 b6 ]; rounds: runtime 25, oracle 26; 
# random scenario, seed 1421
scenario: random_1421
task:
  task: random_1421
  tree: "(THEN (THEN (OR b0 b1) (AND b2 b3 b4 b5)) (WHILE (OR b6 (OR b7 b8)) m0) (AND (WHILE (WHILE b9 m1) m2) (AND b10 b11 b12) (AND b13 w14)))"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2}
    b1: {duration: 2, preconditions: ["e1"]}
    b2: {duration: 0.5, effects: ["p0"], capabilities: [lift]}
    b3: {duration: 2, preconditions: ["e0"]}
    b4: {duration: 1.5}
    b5: {duration: 0.5, effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm]}
    b6: {duration: 0.5}
    b7: {duration: 1, preconditions: ["p1"], resources: [left_arm]}
    b8: {duration: 2, resources: [left_arm, right_arm]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm]}
    b9: {duration: 0.5, preconditions: ["p1"], resources: [left_arm], capabilities: [lift]}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm], capabilities: [lift]}
    m2: {kind: maintain, condition: h2, duration: 1.5, resources: [left_arm], suitability: 0.5}
    b10: {duration: 0.5, effects: ["p2"], capabilities: [camera]}
    b11: {duration: 1.5, preconditions: ["e1"], suitability: 2}
    b12: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2}
    b13: {duration: 0.5, preconditions: ["p0"], effects: ["!h0"], resources: [body, right_arm]}
    w14: {kind: condition, condition: p1, resources: [sensor]}
robots:
  - {id: r1, capabilities: [arm, camera, lift]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [camera, lift]}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 1, set: {h1: false}}
  - {at: 2, set: {e0: true}}
clock: {kind: virtual}
seed: 1421
