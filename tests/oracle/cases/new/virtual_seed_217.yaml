# oracle_test virtual seed 217 (generator seed 217): makespan: runtime 13.5, oracle 12.5; behaviors of r1: runtime [b0 b1 b11 b12 b13 b14 b7 b8 b9 m0 w10 ], oracle [b0 b1 b11 b12 b13 b14 b7 b9 m0 w10 ]; behaviors of r2: runtime [b0 b12 b13 m1 ], oracle [b0 b12 b13 b8 m1 ]; rounds: runtime 27, oracle 26; 
# random scenario, seed 217
scenario: random_217
task:
  task: random_217
  tree: "(THEN (WHILE b0 m0) (OR (THEN b0 (OR b1 b2)) (OR (THEN b3 b4 b5) b6)) (AND (THEN b7 b8) (WHILE b9 m1)) (WHILE (THEN (AND w10 b11) b12 b13) b14))"
  goals: {"0.0": {name: g0, collaboration: joint}, "0.2": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1, effects: ["p0"]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm]}
    b1: {duration: 1, preconditions: ["p0"], effects: ["p1"], object: o1}
    b2: {duration: 2, resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2, object: o1}
    b3: {duration: 0.5, effects: ["p2"], resources: [body, right_arm], capabilities: [camera], object: o0}
    b4: {duration: 3, object: o1}
    b5: {duration: 0.5, resources: [left_arm, right_arm]}
    b6: {duration: 3, effects: ["p3"], object: o1}
    b7: {duration: 3, preconditions: ["p0"], resources: [left_arm, right_arm]}
    b8: {duration: 1, resources: [body, left_arm], object: o1}
    b9: {duration: 2, preconditions: ["e0"], resources: [left_arm, right_arm], object: o0}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [right_arm]}
    w10: {kind: condition, condition: p0, resources: [sensor], object: o0}
    b11: {duration: 0.5, resources: [left_arm, right_arm], suitability: 3, object: o1}
    b12: {duration: 1, effects: ["p4"], collaboration: joint, min_agents: 2, max_agents: 2}
    b13: {duration: 0.5, preconditions: ["p4"], effects: ["p5"], collaboration: joint, min_agents: 2, max_agents: 2}
    b14: {duration: 2, preconditions: ["!z1"], resources: [body, right_arm]}
robots:
  - {id: r1, capabilities: [camera]}
  - {id: r2, capabilities: [lift], position: [3, 4]}
world:
  predicates: {e0: false, h1: true}
  objects: {o0: [2, 2], o1: [3, 3]}
events:
  - {at: 2, set: {h1: false}}
  - {at: 4, set: {e0: true}}
  - {at: 7, set: {h0: true}}
clock: {kind: virtual}
seed: 217
