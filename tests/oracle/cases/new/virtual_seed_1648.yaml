# oracle_test virtual seed 1648 (generator seed 1648): makespan: runtime 4.5, oracle 2.5; behaviors of r1: runtime [b12 b13 b14 b7 ], oracle [b12 b14 b7 ]; rounds: runtime 9, oracle 7; 
# random scenario, seed 1648
scenario: random_1648
task:
  task: random_1648
  tree: "(OR (WHILE (AND (THEN b0 w1 w2 w3) (WHILE b4 m0) (THEN b5 b6)) m1) (AND (THEN b7 b8 b9) (THEN b10 b11) b12 (AND b13 b14)))"
  goals: {"0": {name: g0, collaboration: exclusive}, "0.0.0.2": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, effects: ["p0"]}
    w1: {kind: condition, condition: p0, capabilities: [camera], object: o0}
    w2: {kind: condition, condition: i1, suitability: 3}
    w3: {kind: condition, condition: i0}
    b4: {duration: 0.5, preconditions: ["i1"], collaboration: joint, min_agents: 3, max_agents: 4}
    m0: {kind: maintain, condition: h0, duration: 3, object: o0}
    b5: {duration: 0.5}
    b6: {duration: 3, effects: ["p1"], resources: [body, left_arm], object: o0}
    m1: {kind: maintain, condition: h1, duration: 2, capabilities: [camera], suitability: 2, object: o0}
    b7: {duration: 2, preconditions: ["!z2"], effects: ["p2"], object: o0}
    b8: {duration: 2, collaboration: joint, min_agents: 3, max_agents: 4}
    b9: {duration: 3}
    b10: {duration: 0.5, effects: ["p3"], object: o0}
    b11: {duration: 0.5, capabilities: [camera], object: o0}
    b12: {duration: 2, preconditions: ["i1"], resources: [left_arm, right_arm], suitability: 0.5}
    b13: {duration: 2, capabilities: [arm], object: o0}
    b14: {duration: 0.5, effects: ["p4"], suitability: 3}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [arm, camera], position: [6, 6]}
  - {id: r3, capabilities: [arm, camera], position: [5, 3]}
  - {id: r4, position: [5, 3], speed: 0.5}
  - {id: r5, capabilities: [camera, lift]}
  - {id: r6, capabilities: [camera], position: [6, 4], speed: 2}
world:
  predicates: {i0: true, i1: true}
  objects: {o0: [6, 1]}
clock: {kind: virtual}
seed: 1648
