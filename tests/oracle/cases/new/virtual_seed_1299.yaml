# oracle_test virtual seed 1299 (generator seed 1299): makespan: runtime 8, oracle 9; behaviors of r3: runtime [b10 b3 ], oracle [b10 b11 b13 b3 ]; rounds: runtime 13, oracle 17; 
# random scenario, seed 1299
scenario: random_1299
task:
  task: random_1299
  tree: "(WHILE (AND (AND b0 (THEN b1 w2) b3 b4) (OR b5 (THEN b6 b7) b8) (AND b9 b10) (THEN b11 (OR b12 b13))) m0)"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.3.1": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["!z0"], effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm], object: o1}
    b1: {duration: 2, effects: ["p1"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, object: o0}
    w2: {kind: condition, condition: i1, resources: [sensor], capabilities: [lift, camera], object: o2}
    b3: {duration: 2, effects: ["p2"]}
    b4: {duration: 1, capabilities: [arm], suitability: 0.5}
    b5: {duration: 2, resources: [body, left_arm], capabilities: [lift]}
    b6: {duration: 0.5, effects: ["p3"], capabilities: [lift], object: o0}
    b7: {duration: 2, preconditions: ["p3"], effects: ["p4"], collaboration: joint, min_agents: 2, max_agents: 3}
    b8: {duration: 0.5, capabilities: [camera], object: o0}
    b9: {duration: 2, capabilities: [arm]}
    b10: {duration: 2, effects: ["p5"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm], suitability: 3}
    b11: {duration: 0.5}
    b12: {duration: 2, preconditions: ["i1"], object: o2}
    b13: {duration: 0.5, preconditions: ["i0"]}
    m0: {kind: maintain, condition: h0, duration: 2, object: o0}
robots:
  - {id: r1, capabilities: [lift]}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3, capabilities: [arm, camera, lift], position: [1, 4], suitability: {b7: 0.5}}
world:
  predicates: {e0: false, i0: true, i1: true}
  objects: {o0: [3, 5], o1: [1, 6], o2: [5, 1]}
events:
  - {at: 2, set: {e0: true}}
  - {at: 2.5, set: {h0: true}}
  - {at: 5, set: {h0: false}}
clock: {kind: virtual}
seed: 1299
