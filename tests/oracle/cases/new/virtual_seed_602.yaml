# oracle_test virtual seed 602 (generator seed 602): behaviors of r1: runtime [b0 b5 m0 ], oracle [b0 m0 ]; behaviors of r5: runtime [b4 ], oracle [b4 b5 ]; 
# random scenario, seed 602
scenario: random_602
task:
  task: random_602
  tree:
    - "(OR (THEN b0 b1) b2)"
    - "(AND b3 (OR (WHILE (THEN b4 b5) m0) b2))"
  goals: {"1.1.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["i0"], effects: ["p0"], resources: [body, left_arm], collaboration: joint, min_agents: 3, max_agents: 3}
    b1: {duration: 3, capabilities: [camera]}
    b2: {duration: 3, resources: [left_arm, right_arm]}
    b3: {duration: 0.5, resources: [right_arm]}
    b4: {duration: 2, preconditions: ["i0"], resources: [left_arm, right_arm], object: o2}
    b5: {duration: 3, preconditions: ["i0"], effects: ["p1"], collaboration: joint, min_agents: 4, max_agents: 4}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [right_arm], suitability: 2}
robots:
  - {id: r1, capabilities: [arm, lift], position: [2, 4], speed: 2}
  - {id: r2, position: [0, 5], speed: 2}
  - {id: r3, capabilities: [arm, camera, lift]}
  - {id: r4, position: [2, 1], speed: 2}
  - {id: r5, capabilities: [arm, camera], speed: 0.5}
world:
  predicates: {i0: true}
  objects: {o0: [2, 5], o1: [2, 0], o2: [2, 3]}
events:
  - {at: 5, set: {h0: false}}
clock: {kind: virtual}
seed: 602
