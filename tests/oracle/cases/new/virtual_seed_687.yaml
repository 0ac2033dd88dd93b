# oracle_test virtual seed 687 (generator seed 687): behaviors of r1: runtime [b0 b1 ], oracle [b0 b1 b3 ]; behaviors of r2: runtime [b2 b3 ], oracle [b2 ]; 
# random scenario, seed 687
scenario: random_687
task:
  task: random_687
  tree: "(AND b0 b1 (THEN b2 b3) (WHILE b4 m0))"
  behaviors:
    b0: {duration: 0.5}
    b1: {duration: 3, effects: ["p0"], resources: [right_arm], suitability: 2}
    b2: {duration: 1, preconditions: ["e0"], resources: [right_arm]}
    b3: {duration: 1}
    b4: {duration: 1.5, resources: [left_arm, right_arm]}
    m0: {kind: maintain, condition: h0, duration: 0.5, capabilities: [arm]}
robots:
  - {id: r1, speed: 2}
  - {id: r2, speed: 2}
  - {id: r3, capabilities: [arm, camera]}
  - {id: r4, capabilities: [arm, camera], speed: 0.5}
  - {id: r5, capabilities: [arm, camera, lift]}
  - {id: r6, capabilities: [arm]}
  - {id: r7, capabilities: [lift], speed: 2}
  - {id: r8}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 0.5, set: {e0: true}}
  - {at: 1, set: {h0: false}}
clock: {kind: virtual}
seed: 687
