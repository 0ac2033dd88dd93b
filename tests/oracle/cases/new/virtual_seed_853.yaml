# oracle_test virtual seed 853 (generator seed 853): behaviors of r2: runtime [b0 b8 ], oracle [b0 b2 b8 ]; behaviors of r5: runtime [], oracle [b2 ]; behaviors of r6: runtime [b5 ], oracle [b2 b5 ]; rounds: runtime 22, oracle 24; 
# random scenario, seed 853
scenario: random_853
task:
  task: random_853
  tree: "(AND (WHILE (THEN (WHILE (AND b0 b1 b2) m0) (AND w3 b4)) m1) (AND b5 b6 b7) (THEN (THEN b8 (WHILE (AND b9 b10 b11) b12)) (THEN b13 b14 b15 b4)))"
  behaviors:
    b0: {duration: 3, effects: ["p0"], suitability: 3, object: o0}
    b1: {duration: 3, preconditions: ["i0", "!z0"], capabilities: [arm], suitability: 0.5, object: o0, failure_rate: 0.2, max_retries: 2}
    b2: {duration: 1.5, preconditions: ["i1"], collaboration: joint, min_agents: 3, max_agents: 3, object: o0}
    m0: {kind: maintain, condition: h0, duration: 0.5, capabilities: [lift], object: o0}
    w3: {kind: condition, condition: p0, capabilities: [arm], object: o0}
    b4: {duration: 2, resources: [body, right_arm], collaboration: joint, min_agents: 4, max_agents: 4, capabilities: [arm]}
    m1: {kind: maintain, condition: h1, duration: 0.5, capabilities: [camera], suitability: 3}
    b5: {duration: 2, object: o0, failure_rate: 0.2, max_retries: 1}
    b6: {duration: 3, effects: ["p1"], capabilities: [arm], object: o0, failure_rate: 0.6, max_retries: 1}
    b7: {duration: 1.5, preconditions: ["i0"], effects: ["p2"], collaboration: joint, min_agents: 4, max_agents: 4, capabilities: [arm], object: o0}
    b8: {duration: 1, preconditions: ["e0"], resources: [body, left_arm], capabilities: [camera], suitability: 3}
    b9: {duration: 3, effects: ["p3"], object: o0}
    b10: {duration: 3, preconditions: ["e0"], object: o0, failure_rate: 0.2, max_retries: 0}
    b11: {duration: 1.5, collaboration: joint, min_agents: 4, max_agents: 4, failure_rate: 0.2, max_retries: 1}
    b12: {duration: 1, capabilities: [arm]}
    b13: {duration: 3, preconditions: ["!z0"], collaboration: joint, min_agents: 3, max_agents: 3, object: o0}
    b14: {duration: 3, effects: ["p4"], failure_rate: 0.4, max_retries: 2}
    b15: {duration: 1, effects: ["p5"], resources: [right_arm]}
robots:
  - {id: r1, capabilities: [arm, camera, lift], speed: 2}
  - {id: r2, capabilities: [camera], position: [4, 1]}
  - {id: r3, capabilities: [arm], position: [6, 3], suitability: {b10: 0.5}}
  - {id: r4, capabilities: [lift], position: [6, 5]}
  - {id: r5, capabilities: [camera], position: [1, 4], speed: 0.5}
  - {id: r6, capabilities: [arm, camera], position: [0, 0], speed: 0.5}
  - {id: r7, capabilities: [arm, lift], speed: 0.5}
world:
  predicates: {e0: false, h1: true, i0: true, i1: true}
  objects: {o0: [1, 1]}
events:
  - {at: 1, set: {e0: true}}
  - {at: 2, set: {h1: false}}
  - {at: 7, set: {h1: true}}
  - {at: 8, set: {h0: false}}
clock: {kind: virtual}
seed: 853
