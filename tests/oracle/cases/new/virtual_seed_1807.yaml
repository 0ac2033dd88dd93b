# oracle_test virtual seed 1807 (generator seed 1807): behaviors of r1: runtime [b0 b1 b13 b2 b4 b6 b7 b8 b9 m0 m1 w12 ], oracle [b0 b1 b2 b4 b6 b7 b8 b9 m0 m1 w12 ]; behaviors of r4: runtime [b0 b2 b5 ], oracle [b0 b13 b2 b5 ]; rounds: runtime 34, oracle 32; 
# random scenario, seed 1807
scenario: random_1807
task:
  task: random_1807
  tree: "(WHILE (THEN (THEN b0 b1 b2) (THEN (AND b3 b4 b5) b6 b7 b8) (WHILE (THEN b9 b10) m0) (AND b11 (AND w12 b13))) m1)"
  behaviors:
    b0: {duration: 0.5, preconditions: ["e0"], effects: ["p0"], collaboration: joint, min_agents: 3, max_agents: 4}
    b1: {duration: 3, preconditions: ["e0"], effects: ["p1"], capabilities: [arm]}
    b2: {duration: 1.5, preconditions: ["p1"], effects: ["p2"], resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    b3: {duration: 3, preconditions: ["p2"], effects: ["p3"]}
    b4: {duration: 1, capabilities: [arm], suitability: 2}
    b5: {duration: 1, capabilities: [camera]}
    b6: {duration: 1.5, capabilities: [arm], suitability: 3}
    b7: {duration: 0.5, capabilities: [lift]}
    b8: {duration: 1.5, capabilities: [camera]}
    b9: {duration: 3, preconditions: ["p2"], effects: ["p4"], capabilities: [arm]}
    b10: {duration: 3, preconditions: ["e0"], resources: [left_arm], object: o0}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm], object: o0}
    b11: {duration: 2, preconditions: ["p1"], object: o2}
    w12: {kind: condition, condition: p0}
    b13: {duration: 2, preconditions: ["e0"], object: o2}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [right_arm], suitability: 2}
robots:
  - {id: r1, capabilities: [arm, camera, lift], position: [3, 0], speed: 2}
  - {id: r2, capabilities: [arm, lift], position: [0, 0]}
  - {id: r3, capabilities: [lift], position: [6, 1], speed: 2}
  - {id: r4, capabilities: [camera, lift], position: [1, 5]}
world:
  predicates: {e0: false}
  objects: {o0: [3, 0], o1: [6, 1], o2: [0, 1]}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 1807
