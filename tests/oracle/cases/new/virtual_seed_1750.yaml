# oracle_test virtual seed 1750 (generator seed 1750): makespan: runtime 13.5, oracle 18; behaviors of r1: runtime [b0 b1 b2 b5 b7 m0 w3 ], oracle [b0 b1 b2 b4 b5 b7 m0 w3 ]; behaviors of r2: runtime [b10 b11 b12 b13 b14 b2 b4 b8 b9 ], oracle [b10 b11 b12 b13 b14 b2 b8 b9 ]; rounds: runtime 26, oracle 27; 
# random scenario, seed 1750
scenario: random_1750
task:
  task: random_1750
  tree:
    - "(THEN (AND b0 b1 (AND b2 w3) (THEN b4 b5)) (OR b6 b7))"
    - "(WHILE (AND b8 (THEN (AND b9 b10 b11 b12) b13 b14)) m0)"
  goals: {"1": {name: g0, collaboration: joint}, "1.0": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 2, preconditions: ["i0"], effects: ["p0"], capabilities: [lift]}
    b1: {duration: 1.5, suitability: 3}
    b2: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 2}
    w3: {kind: condition, condition: i0, resources: [sensor], capabilities: [arm], suitability: 3}
    b4: {duration: 2, preconditions: ["i0"], effects: ["p1"], resources: [body, left_arm], capabilities: [arm]}
    b5: {duration: 1, preconditions: ["i1"], effects: ["p2"], resources: [body, left_arm], suitability: 3}
    b6: {duration: 3, collaboration: joint, min_agents: 2, max_agents: 2}
    b7: {duration: 0.5, preconditions: ["p2"], effects: ["p3"], capabilities: [lift]}
    b8: {duration: 1, preconditions: ["!z2"], resources: [left_arm]}
    b9: {duration: 1, preconditions: ["i1"], suitability: 2}
    b10: {duration: 1.5, capabilities: [arm]}
    b11: {duration: 1, preconditions: ["i1"]}
    b12: {duration: 0.5, effects: ["p4"], resources: [left_arm]}
    b13: {duration: 0.5, preconditions: ["i1"], resources: [left_arm, right_arm]}
    b14: {duration: 2, effects: ["p5"]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm, lift], speed: 0.5, suitability: {b9: 0.5}}
  - {id: r2, capabilities: [arm]}
world:
  predicates: {h0: true, i0: true, i1: true}
events:
  - {at: 6, set: {h0: false}}
  - {at: 7, set: {h0: true}}
clock: {kind: virtual}
seed: 1750
