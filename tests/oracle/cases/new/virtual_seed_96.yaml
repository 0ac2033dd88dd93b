# oracle_test virtual seed 96 (generator seed 96): makespan: runtime 10, oracle 10.5; behaviors of r1: runtime [b0 b3 b6 b8 m0 ], oracle [b0 b3 b6 m0 ]; behaviors of r3: runtime [b6 b7 w4 ], oracle [b6 b7 b8 w4 ]; rounds: runtime 13, oracle 15; 
# random scenario, seed 96
scenario: random_96
task:
  task: random_96
  tree: "(AND b0 (OR w1 b2) (WHILE (THEN b3 w4 b5) m0) (THEN b6 b7 b8))"
  behaviors:
    b0: {duration: 0.5, resources: [right_arm]}
    w1: {kind: condition, condition: e1, capabilities: [lift]}
    b2: {duration: 1, preconditions: ["e1"], capabilities: [arm], suitability: 3}
    b3: {duration: 1}
    w4: {kind: condition, condition: e0, capabilities: [camera], suitability: 0.5}
    b5: {duration: 0.5, capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm]}
    b6: {duration: 3, collaboration: joint, min_agents: 3, max_agents: 3, suitability: 3}
    b7: {duration: 2, capabilities: [camera]}
    b8: {duration: 1.5, preconditions: ["e0"], capabilities: [lift]}
robots:
  - {id: r1, capabilities: [lift], speed: 0.5}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [camera, lift], speed: 0.5, suitability: {b6: 2}}
world:
  predicates: {e0: false, e1: false, h0: true}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 3, set: {e0: true}}
clock: {kind: virtual}
seed: 96
