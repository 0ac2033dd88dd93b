# oracle_test virtual seed 1539 (generator seed 1539): makespan: runtime 11.5, oracle 10.5; rounds: runtime 12, oracle 13; 
# random scenario, seed 1539
scenario: random_1539
task:
  task: random_1539
  tree: "(AND (WHILE b0 m0) (THEN (OR b1 b2 b3) b4) (THEN b5 b6))"
  behaviors:
    b0: {duration: 1.5, effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5, object: o1}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm]}
    b1: {duration: 1.5, effects: ["p1"], resources: [body, left_arm], capabilities: [camera]}
    b2: {duration: 0.5, effects: ["p2"], resources: [left_arm], object: o2}
    b3: {duration: 3, collaboration: joint, min_agents: 2, max_agents: 2, object: o2}
    b4: {duration: 1, capabilities: [camera], object: o2}
    b5: {duration: 3, suitability: 3, object: o2}
    b6: {duration: 3, effects: ["p3"], capabilities: [arm], object: o2}
robots:
  - {id: r1, capabilities: [camera]}
  - {id: r2, capabilities: [arm, lift], position: [4, 0], speed: 0.5}
world:
  objects: {o0: [6, 2], o1: [1, 0], o2: [1, 0]}
clock: {kind: virtual}
seed: 1539
