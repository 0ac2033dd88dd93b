# oracle_test dense seed 237 (generator seed 2000237): makespan: runtime 8.5, oracle 9; behaviors of r2: runtime [b2 m0 ], oracle [m0 ]; behaviors of r4: runtime [b9 ], oracle [b2 b9 ]; 
# random scenario, seed 2000237
scenario: random_2000237
task:
  task: random_2000237
  tree: "(OR (AND w0 (THEN b1 b2 b3) (THEN b4 b5 b6)) (WHILE (THEN b7 b8 b9 b2) m0))"
  goals: {"0": {name: g0, collaboration: joint}, "0.1.0": {name: g1, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: e0, resources: [sensor], capabilities: [arm]}
    b1: {duration: 1, resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm], suitability: 0.5}
    b2: {duration: 1, effects: ["p0"], object: o2}
    b3: {duration: 2, suitability: 2, object: o0}
    b4: {duration: 2, preconditions: ["e0"], resources: [body, right_arm], capabilities: [camera], suitability: 0.5}
    b5: {duration: 0.5, resources: [body, left_arm], suitability: 3, object: o0}
    b6: {duration: 0.5, effects: ["p1"], resources: [body, left_arm]}
    b7: {duration: 1, resources: [body, left_arm], suitability: 0.5, object: o0}
    b8: {duration: 3, preconditions: ["e0"], effects: ["p2"], resources: [left_arm, right_arm]}
    b9: {duration: 1, resources: [body, left_arm], suitability: 3, object: o2}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], capabilities: [lift], suitability: 3}
robots:
  - {id: r1, position: [1, 1]}
  - {id: r2, capabilities: [camera, lift], speed: 2}
  - {id: r3, capabilities: [arm, camera], position: [0, 5]}
  - {id: r4, capabilities: [lift], position: [4, 3]}
  - {id: r5, capabilities: [arm, lift], position: [6, 1]}
world:
  predicates: {e0: false}
  objects: {o0: [0, 1], o1: [5, 5], o2: [4, 3]}
events:
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 2000237
