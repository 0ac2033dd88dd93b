# oracle_test virtual seed 1063 (generator seed 1063): behaviors of r1: runtime [b10 b5 b6 b8 m0 ], oracle [b10 b5 b6 m0 ]; behaviors of r2: runtime [b0 b6 b7 ], oracle [b0 b6 b7 b8 ]; rounds: runtime 21, oracle 23; 
# random scenario, seed 1063
scenario: random_1063
task:
  task: random_1063
  tree: "(WHILE (AND (AND (THEN b0 b1) (OR b0 (OR b2 b3))) (OR b4 b5) (THEN b6 (THEN b7 b8) b9 b10)) m0)"
  goals: {"0.0.0.1.1": {name: g0, collaboration: exclusive}, "0.0.1": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 0.5, resources: [left_arm, right_arm], object: o0}
    b1: {duration: 3, object: o0}
    b2: {duration: 0.5, preconditions: ["!z1"], collaboration: joint, min_agents: 2, max_agents: 2}
    b3: {duration: 1.5, object: o0}
    b4: {duration: 2, preconditions: ["!z0"], effects: ["p0"], capabilities: [camera]}
    b5: {duration: 0.5, capabilities: [camera]}
    b6: {duration: 0.5, preconditions: ["!z0"], effects: ["p1"], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 2}
    b7: {duration: 0.5, preconditions: ["e0"], effects: ["p2"], capabilities: [lift], suitability: 2}
    b8: {duration: 1.5, preconditions: ["e0"]}
    b9: {duration: 3, resources: [body, left_arm], capabilities: [camera]}
    b10: {duration: 1}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [arm, camera], position: [1, 6]}
  - {id: r2, capabilities: [lift], position: [1, 4]}
  - {id: r3, capabilities: [camera], speed: 2}
world:
  predicates: {e0: false, i0: true, i1: true}
  objects: {o0: [1, 1], o1: [3, 5]}
events:
  - {at: 0.5, set: {h0: true}}
  - {at: 2, set: {h0: false}}
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 1063
