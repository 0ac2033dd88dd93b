# oracle_test virtual seed 689 (generator seed 689): behaviors of r2: runtime [b5 ], oracle [b1 b5 ]; behaviors of r3: runtime [b0 b1 ], oracle [b0 ]; 
# random scenario, seed 689
scenario: random_689
task:
  task: random_689
  tree: "(WHILE (WHILE (AND (THEN b0 b1 b2 b3) (OR b4 b5) (THEN b6 b7)) m0) m1)"
  behaviors:
    b0: {duration: 1, resources: [left_arm, right_arm]}
    b1: {duration: 1, effects: ["p0"], resources: [body, right_arm], object: o1}
    b2: {duration: 1.5, preconditions: ["u1"], capabilities: [lift], object: o1}
    b3: {duration: 1, effects: ["p2"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 0.5}
    b4: {duration: 1}
    b5: {duration: 0.5, capabilities: [lift], failure_rate: 0.6, max_retries: 0}
    b6: {duration: 2, suitability: 3}
    b7: {duration: 3, preconditions: ["i0"], effects: ["p3"], capabilities: [lift], object: o0}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm], suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm], object: o1}
robots:
  - {id: r1, capabilities: [arm, lift], position: [5, 4], speed: 0.5}
  - {id: r2, capabilities: [lift], position: [0, 1]}
  - {id: r3, capabilities: [camera], position: [1, 6]}
world:
  predicates: {i0: true, i1: true}
  objects: {o0: [6, 4], o1: [4, 2], o2: [4, 5]}
events:
  - {at: 5, set: {h1: false}}
clock: {kind: virtual}
seed: 689
