# oracle_test virtual seed 758 (generator seed 758): makespan: runtime 13, oracle 10; behaviors of r1: runtime [b0 b1 b16 b4 m0 ], oracle [b0 b14 b16 b5 m0 w17 w6 ]; behaviors of r2: runtime [b12 b13 b14 b15 b16 b3 b5 w17 w6 ], oracle [b1 b12 b13 b15 b16 b3 b4 ]; 
# random scenario, seed 758
scenario: random_758
task:
  task: random_758
  tree: "(AND (AND b0 (OR b1 b2) b3 b4) (OR (WHILE (THEN b5 w6) m0) (THEN b7 b8 b9) (THEN b10 w11)) (AND (AND b12 b13 b14) b15 b16 w17))"
  goals: {"0.1.0.0": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, resources: [right_arm], suitability: 2}
    b1: {duration: 3, preconditions: ["i0"], effects: ["p0"]}
    b2: {duration: 1.5, effects: ["p1"], capabilities: [arm], suitability: 0.5}
    b3: {duration: 0.5, resources: [body, right_arm]}
    b4: {duration: 2, preconditions: ["i0"], effects: ["p2"], capabilities: [arm]}
    b5: {duration: 1.5, effects: ["p3"], resources: [body, right_arm], suitability: 0.5}
    w6: {kind: condition, condition: p3}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], suitability: 0.5}
    b7: {duration: 2, effects: ["p4"], suitability: 3}
    b8: {duration: 1.5, effects: ["p5"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera]}
    b9: {duration: 1.5, preconditions: ["p5"], effects: ["p6"]}
    b10: {duration: 0.5, resources: [body, left_arm]}
    w11: {kind: condition, condition: i0, resources: [sensor]}
    b12: {duration: 0.5, effects: ["h0"], capabilities: [camera]}
    b13: {duration: 1, preconditions: ["i0"], capabilities: [camera]}
    b14: {duration: 2, preconditions: ["i0"]}
    b15: {duration: 3, preconditions: ["i0"], resources: [right_arm]}
    b16: {duration: 3, collaboration: joint, min_agents: 2, max_agents: 2}
    w17: {kind: condition, condition: i0}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 0.5}
  - {id: r2, capabilities: [arm, camera]}
world:
  predicates: {i0: true}
events:
  - {at: 5, set: {h0: false}}
clock: {kind: virtual}
seed: 758
