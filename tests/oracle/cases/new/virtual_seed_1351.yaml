# oracle_test virtual seed 1351 (generator seed 1351): outcome: runtime done, oracle stalled; makespan: runtime 28, oracle 16; behaviors of r1: runtime [b0 b1 b10 b11 b12 b14 b2 b3 b8 m0 w13 w9 ], oracle [b0 b1 b10 b11 b2 m0 w9 ]; rounds: runtime 21, oracle 14; 
# random scenario, seed 1351
scenario: random_1351
task:
  task: random_1351
  tree: "(AND (THEN b0 b1 b2 b3) (OR (AND b4 b5) b6 b7 b8) (THEN (WHILE (AND w9 b10 b11) m0) (OR (THEN b12 w13 b14) (THEN b15 b16))))"
  goals: {"0": {name: g0, collaboration: exclusive}, "0.2.1.1": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, effects: ["p0"]}
    b1: {duration: 1}
    b2: {duration: 2, effects: ["p1"]}
    b3: {duration: 3, preconditions: ["p0"], effects: ["p2"], capabilities: [camera], object: o1}
    b4: {duration: 2, capabilities: [camera], object: o1}
    b5: {duration: 3, effects: ["p3"], resources: [left_arm, right_arm], object: o1}
    b6: {duration: 3, object: o1}
    b7: {duration: 3, object: o1}
    b8: {duration: 0.5, preconditions: ["e0", "!z0"], effects: ["p4"], resources: [right_arm], suitability: 2, object: o1}
    w9: {kind: condition, condition: e0, resources: [sensor], suitability: 0.5}
    b10: {duration: 0.5, preconditions: ["e0"], object: o1}
    b11: {duration: 3, effects: ["p5"]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [right_arm], object: o0}
    b12: {duration: 2, preconditions: ["p5"], resources: [body, left_arm]}
    w13: {kind: condition, condition: e0}
    b14: {duration: 1}
    b15: {duration: 1, effects: ["!h0"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5}
    b16: {duration: 2, preconditions: ["p5"], object: o0}
robots:
  - {id: r1, capabilities: [camera], position: [3, 4], speed: 0.5}
  - {id: r2}
world:
  predicates: {e0: false}
  objects: {o0: [3, 3], o1: [3, 3]}
events:
  - {at: 2.5, set: {e0: true}}
clock: {kind: virtual}
seed: 1351
