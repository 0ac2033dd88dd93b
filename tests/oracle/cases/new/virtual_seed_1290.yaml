# oracle_test virtual seed 1290 (generator seed 1290): behaviors of r1: runtime [b0 b11 b2 b3 b6 b7 b8 w4 w5 ], oracle [b0 b11 b6 b7 b8 ]; behaviors of r3: runtime [b1 w9 ], oracle [b1 b2 b3 w4 w5 w9 ]; rounds: runtime 20, oracle 22; 
# random scenario, seed 1290
scenario: random_1290
task:
  task: random_1290
  tree: "(AND (THEN b0 b1 (AND b2 b3 w4) w5) (WHILE (THEN b6 b7 (AND b8 w9) (OR b10 b11)) m0))"
  goals: {"0.0.2": {name: g0, collaboration: exclusive}, "0.1": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 2}
    b1: {duration: 2, capabilities: [camera]}
    b2: {duration: 0.5, resources: [body, right_arm]}
    b3: {duration: 1, preconditions: ["e0"]}
    w4: {kind: condition, condition: e0, resources: [sensor], suitability: 2}
    w5: {kind: condition, condition: i0}
    b6: {duration: 3, preconditions: ["e0"], effects: ["p0"], resources: [left_arm]}
    b7: {duration: 1.5, resources: [left_arm]}
    b8: {duration: 1, preconditions: ["i0"]}
    w9: {kind: condition, condition: p0, resources: [sensor], capabilities: [camera]}
    b10: {duration: 3, preconditions: ["e0"]}
    b11: {duration: 0.5, capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 3}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [camera], suitability: {b8: 2}}
  - {id: r3, capabilities: [arm, camera]}
  - {id: r4, capabilities: [arm, camera], speed: 2, suitability: {w5: 0.5}}
  - {id: r5, capabilities: [camera]}
  - {id: r6, speed: 0.5}
  - {id: r7, capabilities: [lift]}
  - {id: r8, capabilities: [camera, lift]}
world:
  predicates: {e0: false, i0: true}
events:
  - {at: 1, set: {e0: true}}
clock: {kind: virtual}
seed: 1290
