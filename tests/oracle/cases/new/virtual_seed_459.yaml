# oracle_test virtual seed 459 (generator seed 459): behaviors of r1: runtime [b10 b2 b2 b6 b7 b8 m0 ], oracle [b10 b12 b2 b2 b6 b8 m0 ]; behaviors of r2: runtime [b12 b2 b4 w5 ], oracle [b2 b4 b7 w5 ]; rounds: runtime 24, oracle 26; 
# random scenario, seed 459
scenario: random_459
task:
  task: random_459
  tree: "(AND (OR w0 (AND w1 b2)) (THEN (OR b3 b2) b4) (THEN (AND w5 b6) (WHILE b7 m0) b8) (AND w9 (THEN b10 b11 b12)))"
  goals: {"0.3.1": {name: g0, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: e0, resources: [sensor], object: o2}
    w1: {kind: condition, condition: e0, resources: [sensor], suitability: 2, object: o1}
    b2: {duration: 0.5, collaboration: joint, min_agents: 4, max_agents: 5, object: o0}
    b3: {duration: 1, preconditions: ["e1"], effects: ["p0"], capabilities: [arm], object: o0}
    b4: {duration: 0.5, preconditions: ["!z1"]}
    w5: {kind: condition, condition: e0, resources: [sensor], capabilities: [arm]}
    b6: {duration: 2, preconditions: ["e0"], resources: [left_arm], failure_rate: 0.6, max_retries: 0}
    b7: {duration: 1.5, effects: ["p1"]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [camera], suitability: 2}
    b8: {duration: 3, effects: ["p2"], resources: [right_arm], suitability: 2}
    w9: {kind: condition, condition: e1, capabilities: [camera], suitability: 0.5}
    b10: {duration: 0.5, preconditions: ["e0"], effects: ["h0"]}
    b11: {duration: 1, preconditions: ["!z2"], capabilities: [lift]}
    b12: {duration: 1.5, effects: ["p3", "!h0"]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [0, 6]}
  - {id: r2, capabilities: [arm], position: [6, 3]}
  - {id: r3, position: [1, 0]}
  - {id: r4, capabilities: [arm, lift], position: [3, 1]}
  - {id: r5, capabilities: [camera], position: [0, 3]}
  - {id: r6, capabilities: [camera, lift], position: [4, 6]}
  - {id: r7, capabilities: [arm]}
world:
  predicates: {e0: false, e1: false}
  objects: {o0: [0, 6], o1: [0, 5], o2: [6, 1]}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 2.5, set: {h0: true}}
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 459
