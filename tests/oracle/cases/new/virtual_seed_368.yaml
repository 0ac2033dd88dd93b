# oracle_test virtual seed 368 (generator seed 368): behaviors of r1: runtime [m0 m1 ], oracle [b3 m0 m1 ]; behaviors of r2: runtime [b0 b1 b2 b3 ], oracle [b0 b1 b2 ]; 
# random scenario, seed 368
scenario: random_368
task:
  task: random_368
  tree: "(WHILE (AND (WHILE b0 m0) (THEN b1 b2 b3 b4)) m1)"
  behaviors:
    b0: {duration: 1.5}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm]}
    b1: {duration: 2, suitability: 0.5}
    b2: {duration: 0.5, effects: ["h0"], resources: [left_arm, right_arm], object: o0}
    b3: {duration: 1, resources: [left_arm], object: o1}
    b4: {duration: 0.5, preconditions: ["i1"], effects: ["p0"], collaboration: joint, min_agents: 4, max_agents: 4}
    m1: {kind: maintain, condition: h1, duration: 0.5, object: o0}
robots:
  - {id: r1}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3, capabilities: [arm, lift], position: [2, 0]}
  - {id: r4, capabilities: [lift]}
  - {id: r5, capabilities: [arm, camera]}
  - {id: r6, capabilities: [arm, lift], position: [3, 5]}
  - {id: r7, capabilities: [lift], position: [3, 4]}
world:
  predicates: {h1: true, i0: true, i1: true}
  objects: {o0: [5, 4], o1: [6, 2], o2: [1, 2]}
events:
  - {at: 1, set: {h0: false}}
clock: {kind: virtual}
seed: 368
