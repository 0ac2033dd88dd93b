# oracle_test virtual seed 1464 (generator seed 1464): behaviors of r1: runtime [b6 b7 b8 b9 ], oracle [b6 b7 b8 ]; behaviors of r3: runtime [b0 b8 ], oracle [b0 b8 b9 ]; 
# random scenario, seed 1464
scenario: random_1464
task:
  task: random_1464
  tree: "(WHILE (WHILE (AND b0 (AND (AND b1 (OR b2 b3)) (OR b4 w5 b6) (THEN b7 b8 b9))) m0) m1)"
  behaviors:
    b0: {duration: 0.5, effects: ["p0"], capabilities: [lift], object: o2}
    b1: {duration: 3, preconditions: ["i1"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 3, object: o0}
    b2: {duration: 3, capabilities: [lift]}
    b3: {duration: 2, effects: ["p1"]}
    b4: {duration: 1}
    w5: {kind: condition, condition: i1}
    b6: {duration: 0.5, preconditions: ["i0"], resources: [right_arm], capabilities: [lift]}
    b7: {duration: 2, effects: ["p2"], capabilities: [lift]}
    b8: {duration: 0.5, resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [lift], suitability: 2}
    b9: {duration: 2, resources: [right_arm], object: o2}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 1.5, resources: [left_arm], capabilities: [lift]}
robots:
  - {id: r1, capabilities: [lift], position: [6, 3], speed: 0.5}
  - {id: r2, capabilities: [arm], position: [2, 6]}
  - {id: r3, capabilities: [lift], position: [5, 6], speed: 0.5, suitability: {w5: 0.5}}
world:
  predicates: {e0: false, h1: true, i0: true, i1: true}
  objects: {o0: [1, 5], o1: [2, 1], o2: [1, 2]}
events:
  - {at: 0.5, set: {e0: true}}
  - {at: 5, set: {h1: false}}
clock: {kind: virtual}
seed: 1464
