# oracle_test virtual seed 1416 (generator seed 1416): makespan: runtime 36, oracle 32; 
# random scenario, seed 1416
scenario: random_1416
task:
  task: random_1416
  tree:
    - "(THEN b0 (AND b1 (WHILE b2 b1) b3 b4) (THEN b5 b6 (AND b7 b8)) (THEN b9 b10))"
    - "(AND (AND w11 (AND b12 b13)) (AND (OR b14 b15) b16 b17))"
  goals: {"0": {name: g0, collaboration: exclusive}, "1.1.0": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1.5, resources: [left_arm, right_arm]}
    b1: {duration: 0.5, resources: [right_arm]}
    b2: {duration: 2, preconditions: ["!z1"]}
    b3: {duration: 1.5, preconditions: ["i0"]}
    b4: {duration: 2}
    b5: {duration: 1.5}
    b6: {duration: 1, preconditions: ["e0"]}
    b7: {duration: 1.5, suitability: 3}
    b8: {duration: 0.5, effects: ["p0"], resources: [right_arm]}
    b9: {duration: 1.5, preconditions: ["i1"]}
    b10: {duration: 2, preconditions: ["p0"]}
    w11: {kind: condition, condition: i1}
    b12: {duration: 1.5, resources: [left_arm], suitability: 2}
    b13: {duration: 2, preconditions: ["u1"], effects: ["p2"], suitability: 0.5}
    b14: {duration: 2, preconditions: ["i1"], effects: ["p3"], resources: [left_arm, right_arm]}
    b15: {duration: 3, resources: [body, right_arm]}
    b16: {duration: 1.5, suitability: 2}
    b17: {duration: 0.5}
robots:
  - {id: r1, speed: 0.5}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 1416
