# oracle_test dense seed 927 (generator seed 2000927): makespan: runtime 16.5, oracle 17.5; behaviors of r1: runtime [b10 b12 b3 b4 b5 m0 m1 m2 m3 w1 w6 w7 w8 ], oracle [b10 b12 b2 b3 b4 b5 m0 m1 m2 m3 w1 w6 w7 w8 ]; behaviors of r3: runtime [b2 ], oracle []; 
# random scenario, seed 2000927
scenario: random_2000927
task:
  task: random_2000927
  tree: "(THEN (WHILE (THEN b0 w1 b2) m0) (THEN b3 b4 (WHILE b5 m1) (THEN w6 w7)) (WHILE (WHILE w8 m2) m3) (THEN (OR b9 b10 b11) b12 (THEN b13 b9 b14) b15))"
  goals: {"0.0.0": {name: g0, collaboration: joint}, "0.3": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 2, resources: [body, right_arm]}
    w1: {kind: condition, condition: e1, resources: [sensor], suitability: 3}
    b2: {duration: 2, preconditions: ["e0"], effects: ["p0"], resources: [right_arm], capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 1.5}
    b3: {duration: 1, effects: ["p1"]}
    b4: {duration: 1.5, effects: ["!h0"], suitability: 3}
    b5: {duration: 1, resources: [left_arm], suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [right_arm]}
    w6: {kind: condition, condition: e1}
    w7: {kind: condition, condition: e1, resources: [sensor], capabilities: [arm]}
    w8: {kind: condition, condition: e1, suitability: 2}
    m2: {kind: maintain, condition: h2, duration: 1.5, resources: [right_arm], suitability: 3}
    m3: {kind: maintain, condition: h3, duration: 1, resources: [left_arm], suitability: 2}
    b9: {duration: 2, capabilities: [arm], suitability: 0.5}
    b10: {duration: 1, preconditions: ["e0"], resources: [left_arm, right_arm]}
    b11: {duration: 1.5, resources: [left_arm], capabilities: [arm]}
    b12: {duration: 3, resources: [right_arm], capabilities: [arm]}
    b13: {duration: 2, preconditions: ["p0"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b14: {duration: 0.5, resources: [left_arm, right_arm]}
    b15: {duration: 0.5, resources: [left_arm], suitability: 0.5}
robots:
  - {id: r1, capabilities: [arm]}
  - {id: r2}
  - {id: r3, capabilities: [arm], speed: 2}
  - {id: r4}
  - {id: r5, capabilities: [arm, camera, lift], speed: 0.5}
world:
  predicates: {e0: false, e1: false, i0: true}
events:
  - {at: 2, set: {e0: true}}
  - {at: 2, set: {h1: false}}
  - {at: 2.5, set: {e1: true}}
clock: {kind: virtual}
seed: 2000927
