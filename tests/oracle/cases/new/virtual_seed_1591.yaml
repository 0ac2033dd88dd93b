# oracle_test virtual seed 1591 (generator seed 1591): makespan: runtime 11.5, oracle 11; behaviors of r1: runtime [b1 b2 b3 b5 m0 ], oracle [b1 b2 b4 b5 m0 ]; behaviors of r2: runtime [b0 b1 b2 b4 ], oracle [b0 b1 b2 b3 ]; rounds: runtime 19, oracle 18; 
# random scenario, seed 1591
scenario: random_1591
task:
  task: random_1591
  tree: "(THEN (WHILE (AND b0 b0) m0) (AND b1 (AND b2 b3) (THEN b4 b5) b6))"
  behaviors:
    b0: {duration: 2}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [camera], object: o2}
    b1: {duration: 3, preconditions: ["e0"], collaboration: joint, min_agents: 2, max_agents: 3}
    b2: {duration: 2, collaboration: joint, min_agents: 3, max_agents: 3}
    b3: {duration: 0.5, effects: ["p0"], capabilities: [camera]}
    b4: {duration: 2, preconditions: ["e1"]}
    b5: {duration: 3, preconditions: ["!z2"], effects: ["!h0"]}
    b6: {duration: 0.5, effects: ["p1"], resources: [body, left_arm], capabilities: [arm], suitability: 2}
robots:
  - {id: r1, capabilities: [camera, lift], position: [4, 5], suitability: {b0: 0.5}}
  - {id: r2, capabilities: [camera], position: [1, 0]}
  - {id: r3, capabilities: [arm], position: [6, 4]}
world:
  predicates: {e0: false, e1: false, i0: true}
  objects: {o0: [3, 6], o1: [0, 0], o2: [6, 3]}
events:
  - {at: 3, set: {e0: true}}
  - {at: 4, set: {e1: true}}
  - {at: 5, set: {h0: false}}
clock: {kind: virtual}
seed: 1591
