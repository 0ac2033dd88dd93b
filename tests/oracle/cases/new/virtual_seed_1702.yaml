# oracle_test virtual seed 1702 (generator seed 1702): behaviors of r1: runtime [b0 b1 b4 ], oracle [b1 b4 ]; behaviors of r2: runtime [b4 ], oracle [b0 b4 ]; 
# random scenario, seed 1702
scenario: random_1702
task:
  task: random_1702
  tree: "(THEN (AND b0 (THEN b1 b2) b3 b4) (WHILE (OR b5 b6 b7 b8) m0))"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.1": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["i1"]}
    b1: {duration: 3, resources: [left_arm], capabilities: [camera]}
    b2: {duration: 2, preconditions: ["i1"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 3}
    b3: {duration: 1.5, capabilities: [arm]}
    b4: {duration: 1.5, collaboration: joint, min_agents: 4, max_agents: 4, capabilities: [camera], suitability: 3}
    b5: {duration: 3, preconditions: ["!z0"], resources: [body, left_arm]}
    b6: {duration: 1.5, suitability: 2}
    b7: {duration: 3, capabilities: [camera], suitability: 0.5}
    b8: {duration: 3, preconditions: ["i0"], capabilities: [camera], suitability: 3}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [camera, lift]}
  - {id: r2, capabilities: [arm, camera]}
  - {id: r3, capabilities: [arm, camera, lift], suitability: {m0: 2}}
  - {id: r4, capabilities: [camera], suitability: {b3: 0.5}}
world:
  predicates: {i0: true, i1: true}
clock: {kind: virtual}
seed: 1702
