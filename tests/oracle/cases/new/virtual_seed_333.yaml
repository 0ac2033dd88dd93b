# oracle_test virtual seed 333 (generator seed 333): makespan: runtime 15.5, oracle 12.5; behaviors of r1: runtime [b0 b10 b11 b4 b8 b9 m1 w13 ], oracle [b0 b10 b11 b4 b7 b8 b9 m1 w13 ]; behaviors of r3: runtime [b0 b12 b14 b6 b7 b8 ], oracle [b0 b12 b14 b6 b8 ]; 
# random scenario, seed 333
scenario: random_333
task:
  task: random_333
  tree: "(AND (OR (THEN b0 b1) (AND b2 b3) (THEN (WHILE b4 m0) b5)) (THEN (WHILE b6 m1) (THEN (AND b7 b8) b9) (THEN b0 b10) (AND b11 b12 w13 b14)))"
  goals: {"0.1.0": {name: g0, collaboration: joint}, "0.1.1": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 2, effects: ["p0"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, object: o0}
    b1: {duration: 1.5, effects: ["p1"], capabilities: [lift], object: o1}
    b2: {duration: 1, preconditions: ["e1"], capabilities: [lift], suitability: 3}
    b3: {duration: 2, suitability: 0.5}
    b4: {duration: 1.5, effects: ["p2"], resources: [left_arm, right_arm], capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 0.5}
    b5: {duration: 1, preconditions: ["e1"]}
    b6: {duration: 3, object: o1}
    m1: {kind: maintain, condition: h1, duration: 0.5}
    b7: {duration: 2, preconditions: ["i0", "!z2"]}
    b8: {duration: 1, resources: [left_arm, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 2}
    b9: {duration: 0.5, preconditions: ["e0"], effects: ["p3"], resources: [left_arm, right_arm]}
    b10: {duration: 2, effects: ["p4"], capabilities: [lift], object: o0}
    b11: {duration: 3, collaboration: joint, min_agents: 2, max_agents: 2}
    b12: {duration: 1, resources: [body, left_arm], suitability: 2, object: o0}
    w13: {kind: condition, condition: p4, resources: [sensor], capabilities: [camera, lift]}
    b14: {duration: 0.5}
robots:
  - {id: r1, capabilities: [camera, lift], position: [3, 2], speed: 2}
  - {id: r2, position: [2, 6], speed: 2}
  - {id: r3, capabilities: [camera, lift], position: [4, 6], speed: 0.5}
world:
  predicates: {e0: false, e1: false, h0: true, i0: true, i1: true}
  objects: {o0: [3, 3], o1: [6, 2]}
events:
  - {at: 1, set: {e0: true}}
  - {at: 3, set: {e1: true}}
clock: {kind: virtual}
seed: 333
