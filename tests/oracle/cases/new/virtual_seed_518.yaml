# oracle_test virtual seed 518 (generator seed 518): behaviors of r2: runtime [b0 b1 b4 b6 b7 ], oracle [b0 b1 b2 b4 ]; behaviors of r3: runtime [b2 b3 b4 ], oracle [b3 b4 b6 b7 ]; 
# random scenario, seed 518
scenario: random_518
task:
  task: random_518
  tree: "(AND (WHILE (THEN b0 b1) m0) b2 b3 (THEN (WHILE b4 b5) b6 b7))"
  behaviors:
    b0: {duration: 3}
    b1: {duration: 0.5, preconditions: ["e0"]}
    m0: {kind: maintain, condition: h0, duration: 1, suitability: 2}
    b2: {duration: 1.5, preconditions: ["!z1"], resources: [body, right_arm]}
    b3: {duration: 2}
    b4: {duration: 3, effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 3}
    b5: {duration: 1, effects: ["!h0"], resources: [left_arm]}
    b6: {duration: 0.5, preconditions: ["e0"], effects: ["!h0"]}
    b7: {duration: 1, effects: ["p1"]}
robots:
  - {id: r1, capabilities: [camera, lift]}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3, capabilities: [arm, camera], speed: 0.5, suitability: {b3: 2}}
world:
  predicates: {e0: false, e1: false, h0: true}
events:
  - {at: 3, set: {e1: true}}
  - {at: 5, set: {e0: true}}
  - {at: 6, set: {h0: false}}
clock: {kind: virtual}
seed: 518
