# oracle_test virtual seed 1371 (generator seed 1371): makespan: runtime 16, oracle 20; behaviors of r1: runtime [b0 b1 b4 b9 ], oracle [b0 b1 b4 b7 b9 w8 ]; behaviors of r2: runtime [b6 b7 w8 ], oracle [b6 ]; rounds: runtime 13, oracle 15; 
# random scenario, seed 1371
scenario: random_1371
task:
  task: random_1371
  tree: "(AND (THEN b0 (AND b1 b2)) (OR b3 b4 (WHILE b5 m0)) (THEN b6 (AND b7 w8) b9))"
  goals: {"0.2.1": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 2, preconditions: ["i0"], resources: [left_arm]}
    b1: {duration: 3}
    b2: {duration: 3, effects: ["p0"], suitability: 0.5}
    b3: {duration: 3, preconditions: ["e0"]}
    b4: {duration: 1, capabilities: [camera]}
    b5: {duration: 3, effects: ["p1"], resources: [left_arm, right_arm], capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
    b6: {duration: 3, resources: [body, right_arm], suitability: 0.5}
    b7: {duration: 2, resources: [body, right_arm]}
    w8: {kind: condition, condition: i0, resources: [sensor]}
    b9: {duration: 3, preconditions: ["e0"]}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 0.5}
  - {id: r2, speed: 0.5}
  - {id: r3, capabilities: [lift]}
  - {id: r4, capabilities: [arm], speed: 2}
  - {id: r5, capabilities: [arm]}
world:
  predicates: {e0: false, h0: true, i0: true}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 1371
