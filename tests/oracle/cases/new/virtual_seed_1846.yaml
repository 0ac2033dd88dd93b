# oracle_test virtual seed 1846 (generator seed 1846): behaviors of r1: runtime [b0 b2 b3 b5 ], oracle [b0 b3 b5 b6 ]; behaviors of r3: runtime [b1 b6 ], oracle [b1 b2 ]; rounds: runtime 17, oracle 20; 
# random scenario, seed 1846
scenario: random_1846
task:
  task: random_1846
  tree: "(OR (AND (AND b0 b1) (AND b2 b1) (THEN b3 b4 b5 b6) b7) (THEN b8 b9 (WHILE b10 m0)))"
  goals: {"0.0.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 0.5, preconditions: ["e1"], suitability: 3}
    b1: {duration: 1.5, resources: [body, right_arm]}
    b2: {duration: 0.5, preconditions: ["e0"]}
    b3: {duration: 1.5}
    b4: {duration: 0.5, preconditions: ["e1"], capabilities: [lift], suitability: 0.5}
    b5: {duration: 1, suitability: 2}
    b6: {duration: 1, preconditions: ["e0"]}
    b7: {duration: 2}
    b8: {duration: 3, preconditions: ["e1"], resources: [right_arm]}
    b9: {duration: 0.5}
    b10: {duration: 1, resources: [body, right_arm], capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [camera], position: [5, 1], speed: 2}
  - {id: r2, capabilities: [arm, lift], speed: 0.5}
  - {id: r3, capabilities: [arm], position: [5, 0]}
  - {id: r4, capabilities: [arm, camera], position: [3, 6]}
  - {id: r5, capabilities: [camera, lift], position: [3, 4], speed: 0.5}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 1, set: {e1: true}}
  - {at: 2.5, set: {e0: true}}
clock: {kind: virtual}
seed: 1846
