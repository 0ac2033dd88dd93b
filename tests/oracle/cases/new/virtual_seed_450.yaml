# oracle_test virtual seed 450 (generator seed 450): makespan: runtime 30.25, oracle 28.25; behaviors of r1: runtime [b0 b1 b11 b12 b2 b3 b5 b9 m0 m1 ], oracle [b0 b1 b11 b12 b2 b3 b5 b6 b9 m0 m1 ]; behaviors of r2: runtime [b10 b12 b4 b6 b7 b8 ], oracle [b10 b12 b4 b7 b8 ]; 
# random scenario, seed 450
scenario: random_450
task:
  task: random_450
  tree: "(THEN (THEN (WHILE b0 m0) (THEN b1 b2 b3 b4) (WHILE (THEN b5 b6) m1)) (THEN (AND b7 b8) b9 b10 b11) b12)"
  goals: {"0.0.2.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1, preconditions: ["e1"], effects: ["p0"], capabilities: [camera]}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm], capabilities: [camera]}
    b1: {duration: 1, preconditions: ["e1"], capabilities: [camera]}
    b2: {duration: 3, resources: [body, left_arm]}
    b3: {duration: 3, preconditions: ["i0"], effects: ["p1"], resources: [body, left_arm]}
    b4: {duration: 0.5, capabilities: [arm]}
    b5: {duration: 2, preconditions: ["e0", "!z1"], resources: [right_arm]}
    b6: {duration: 2, preconditions: ["e1"]}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm]}
    b7: {duration: 0.5, preconditions: ["i0"], capabilities: [arm]}
    b8: {duration: 2, effects: ["p2"], resources: [left_arm], capabilities: [arm]}
    b9: {duration: 3, preconditions: ["e1"], capabilities: [camera], suitability: 2}
    b10: {duration: 1.5, preconditions: ["e0"], effects: ["p3"], capabilities: [arm]}
    b11: {duration: 1.5}
    b12: {duration: 1.5, effects: ["p4"], resources: [body, left_arm], collaboration: joint, min_agents: 3, max_agents: 3}
robots:
  - {id: r1, capabilities: [camera]}
  - {id: r2, capabilities: [arm, camera, lift], speed: 0.5}
  - {id: r3, capabilities: [arm], speed: 2}
  - {id: r4, capabilities: [camera, lift]}
  - {id: r5, capabilities: [arm]}
world:
  predicates: {e0: false, e1: false, i0: true}
events:
  - {at: 2, set: {e0: true}}
  - {at: 2, set: {e1: true}}
clock: {kind: virtual}
seed: 450
