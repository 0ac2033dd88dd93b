# oracle_test virtual seed 366 (generator seed 366): makespan: runtime 15.5, oracle 13; behaviors of r1: runtime [b0 b1 b10 b12 b13 b14 b15 b2 b3 b5 b6 b7 b8 b9 w11 ], oracle [b0 b1 b10 b12 b13 b14 b15 b2 b3 b4 b5 b9 w11 ]; behaviors of r2: runtime [b4 b5 m0 ], oracle [b5 b6 b7 b8 m0 ]; 
# random scenario, seed 366
scenario: random_366
task:
  task: random_366
  tree: "(THEN (AND (AND b0 b1) (THEN b2 b3 b4) (WHILE (THEN b5 b6 (THEN b7 b8)) m0)) (THEN (AND b9 (AND b10 w11)) (THEN b12 b13 b14) b15))"
  goals: {"0.1.0": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 0.5, effects: ["p0"], resources: [left_arm], suitability: 3}
    b1: {duration: 3, effects: ["p1"], resources: [right_arm]}
    b2: {duration: 2, capabilities: [arm], suitability: 3}
    b3: {duration: 1, effects: ["p2"], resources: [left_arm, right_arm]}
    b4: {duration: 0.5, preconditions: ["i1"], effects: ["p3"], resources: [body, right_arm]}
    b5: {duration: 1, preconditions: ["i1"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5}
    b6: {duration: 1.5, capabilities: [arm], suitability: 3}
    b7: {duration: 1.5}
    b8: {duration: 2, preconditions: ["i0"]}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm]}
    b9: {duration: 2, preconditions: ["p0"]}
    b10: {duration: 1.5, resources: [body, right_arm]}
    w11: {kind: condition, condition: p1, resources: [sensor], suitability: 2}
    b12: {duration: 0.5, capabilities: [arm]}
    b13: {duration: 1}
    b14: {duration: 1}
    b15: {duration: 2, resources: [left_arm], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [arm], speed: 2}
world:
  predicates: {i0: true, i1: true}
clock: {kind: virtual}
seed: 366
