# oracle_test virtual seed 269 (generator seed 269): makespan: runtime 8, oracle 6.75; behaviors of r1: runtime [b2 b3 b6 b8 b9 b9 w1 ], oracle [b2 b3 b6 b9 b9 w1 ]; behaviors of r2: runtime [b12 b5 w4 ], oracle [b12 b5 b7 w4 ]; 
# random scenario, seed 269
scenario: random_269
task:
  task: random_269
  tree: "(AND (AND b0 w1) (THEN b2 b3 w4 b5) (THEN b6 (OR b7 b8) b9 b9) (OR b10 b11 b12))"
  goals: {"0.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["i0", "u0"], resources: [left_arm]}
    w1: {kind: condition, condition: e0, resources: [sensor], suitability: 0.5}
    b2: {duration: 0.5, effects: ["p1"], resources: [body, left_arm]}
    b3: {duration: 2, effects: ["p2"]}
    w4: {kind: condition, condition: p1, resources: [sensor]}
    b5: {duration: 3, preconditions: ["p1"], capabilities: [camera]}
    b6: {duration: 1, preconditions: ["e0"]}
    b7: {duration: 1.5, preconditions: ["e0"], effects: ["p3"]}
    b8: {duration: 2, effects: ["p4"], resources: [right_arm]}
    b9: {duration: 1, effects: ["p5"], suitability: 0.5}
    b10: {duration: 2, effects: ["p6"], capabilities: [arm]}
    b11: {duration: 2}
    b12: {duration: 1, resources: [left_arm, right_arm]}
robots:
  - {id: r1, capabilities: [arm, lift], position: [0, 6], suitability: {b7: 0.5}}
  - {id: r2, capabilities: [camera], position: [5, 1], speed: 2, suitability: {b10: 2}}
world:
  predicates: {e0: false, i0: true}
events:
  - {at: 3, set: {e0: true}}
clock: {kind: virtual}
seed: 269
