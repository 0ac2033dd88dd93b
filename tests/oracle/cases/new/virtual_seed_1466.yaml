# oracle_test virtual seed 1466 (generator seed 1466): makespan: runtime 8.5, oracle 8; behaviors of r1: runtime [b4 b5 b6 ], oracle [b4 b5 m0 w2 ]; behaviors of r2: runtime [b0 b3 b4 b7 m0 w2 ], oracle [b0 b3 b4 b6 b7 ]; rounds: runtime 19, oracle 23; 
# random scenario, seed 1466
scenario: random_1466
task:
  task: random_1466
  tree: "(AND (THEN b0 b1 (WHILE w2 m0)) b3 (THEN b4 b5 b6) (WHILE (THEN b7 b8) m1))"
  behaviors:
    b0: {duration: 1.5, effects: ["p0"], collaboration: joint, min_agents: 3, max_agents: 3, object: o1}
    b1: {duration: 1.5, capabilities: [lift], object: o0}
    w2: {kind: condition, condition: i0, resources: [sensor], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm], capabilities: [camera]}
    b3: {duration: 0.5, preconditions: ["e0"], effects: ["!h0"], object: o1}
    b4: {duration: 2, preconditions: ["i0"], effects: ["!h0"], resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 4, suitability: 3, object: o0}
    b5: {duration: 3, preconditions: ["i0"], suitability: 3}
    b6: {duration: 2, effects: ["p1"], resources: [right_arm]}
    b7: {duration: 0.5, preconditions: ["i0"], resources: [right_arm], capabilities: [arm], object: o1}
    b8: {duration: 1, capabilities: [lift], object: o0}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [right_arm]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [0, 4]}
  - {id: r2, capabilities: [arm, camera], position: [4, 1], speed: 0.5}
  - {id: r3, capabilities: [lift], speed: 2}
  - {id: r4, position: [5, 4], speed: 0.5}
world:
  predicates: {e0: false, i0: true}
  objects: {o0: [0, 5], o1: [1, 4]}
events:
  - {at: 1.5, set: {h1: true}}
  - {at: 2.5, set: {e0: true}}
clock: {kind: virtual}
seed: 1466
