# oracle_test virtual seed 317 (generator seed 317): makespan: runtime 7.25, oracle 8.5; rounds: runtime 25, oracle 29; 
# random scenario, seed 317
scenario: random_317
task:
  task: random_317
  tree: "(AND (THEN b0 (WHILE b1 m0) b2 b3) (THEN (THEN b3 b4 b5) (THEN (AND b2 b6) b7)) (WHILE (AND b8 b9 b10 b11) m1))"
  behaviors:
    b0: {duration: 2, preconditions: ["i0"]}
    b1: {duration: 1, effects: ["p0"]}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm], suitability: 2}
    b2: {duration: 2, object: o1}
    b3: {duration: 3, suitability: 3, object: o1}
    b4: {duration: 2, effects: ["p1", "!h0"], resources: [left_arm, right_arm]}
    b5: {duration: 1.5, preconditions: ["i0"], effects: ["p2"], resources: [body, left_arm], object: o1}
    b6: {duration: 3, capabilities: [arm], object: o1}
    b7: {duration: 2, preconditions: ["p2"], resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 3, suitability: 2}
    b8: {duration: 3, effects: ["p3"], resources: [left_arm, right_arm], suitability: 2}
    b9: {duration: 1.5, preconditions: ["i0"], effects: ["p4"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 3, object: o0}
    b10: {duration: 0.5, resources: [right_arm], capabilities: [arm], object: o0}
    b11: {duration: 0.5}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm]}
robots:
  - {id: r1, position: [0, 0], speed: 2}
  - {id: r2, capabilities: [arm], position: [5, 3]}
  - {id: r3, capabilities: [arm], position: [2, 4], speed: 2}
world:
  predicates: {i0: true}
  objects: {o0: [1, 2], o1: [4, 2]}
events:
  - {at: 8, set: {h0: false}}
clock: {kind: virtual}
seed: 317
