# oracle_test virtual seed 905 (generator seed 905): behaviors of r5: runtime [b17 b18 ], oracle [b18 b5 ]; behaviors of r7: runtime [b16 b5 ], oracle [b16 b17 ]; rounds: runtime 24, oracle 31; 
# random scenario, seed 905
scenario: random_905
task:
  task: random_905
  tree: "(AND (THEN (AND b0 b1) (THEN b2 b3) b4) (WHILE (AND b5 b6 b7 (THEN b8 b9 b10)) b11) (AND b12 b13 b14 w15) (AND b16 b17 b18))"
  goals: {"0.1.0.3": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 0.5, capabilities: [camera]}
    b1: {duration: 1, effects: ["p0"], resources: [body, left_arm], capabilities: [lift]}
    b2: {duration: 1.5, preconditions: ["p0"]}
    b3: {duration: 2, preconditions: ["p0"], resources: [left_arm, right_arm], suitability: 0.5}
    b4: {duration: 1, preconditions: ["p0"]}
    b5: {duration: 1.5, effects: ["p1"]}
    b6: {duration: 3, resources: [left_arm]}
    b7: {duration: 1, preconditions: ["e0"], effects: ["p2"], capabilities: [lift], suitability: 2}
    b8: {duration: 3}
    b9: {duration: 3, preconditions: ["e0"]}
    b10: {duration: 1.5, preconditions: ["!z1"], capabilities: [camera]}
    b11: {duration: 1, resources: [body, left_arm]}
    b12: {duration: 1, effects: ["p3"], capabilities: [camera]}
    b13: {duration: 3}
    b14: {duration: 3, effects: ["p4"], capabilities: [lift]}
    w15: {kind: condition, condition: e0}
    b16: {duration: 3, resources: [body, right_arm]}
    b17: {duration: 0.5, preconditions: ["!z0"], effects: ["p5"]}
    b18: {duration: 1.5}
robots:
  - {id: r1, capabilities: [arm], speed: 0.5, suitability: {b11: 0.5}}
  - {id: r2, capabilities: [camera]}
  - {id: r3, capabilities: [lift], speed: 0.5}
  - {id: r4, capabilities: [arm, lift], speed: 0.5}
  - {id: r5}
  - {id: r6, capabilities: [camera]}
  - {id: r7, capabilities: [lift], speed: 2}
world:
  predicates: {e0: false}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 905
