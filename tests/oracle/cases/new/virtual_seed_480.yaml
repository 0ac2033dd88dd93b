# oracle_test virtual seed 480 (generator seed 480): makespan: runtime 17.5, oracle 16.5; rounds: runtime 21, oracle 20; 
# random scenario, seed 480
scenario: random_480
task:
  task: random_480
  tree: "(AND (AND b0 (WHILE (THEN w1 b2) b3) b4 b5) (AND b6 (AND w7 b8) (THEN b9 b10)) b11)"
  goals: {"0.1": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, preconditions: ["e0"], effects: ["p0"], resources: [body, left_arm], object: o0}
    w1: {kind: condition, condition: i0, resources: [sensor], object: o0}
    b2: {duration: 1.5}
    b3: {duration: 0.5, preconditions: ["i0"], resources: [left_arm, right_arm]}
    b4: {duration: 2, preconditions: ["u1"], effects: ["p2"], object: o0}
    b5: {duration: 3, object: o0}
    b6: {duration: 2, effects: ["p3"]}
    w7: {kind: condition, condition: e0, object: o0}
    b8: {duration: 3, effects: ["p4"], resources: [body, left_arm], object: o0}
    b9: {duration: 2, resources: [body, right_arm], object: o0}
    b10: {duration: 1, preconditions: ["e0"], effects: ["p5"], resources: [left_arm, right_arm], suitability: 0.5}
    b11: {duration: 2, effects: ["p6"]}
robots:
  - {id: r1, position: [1, 5]}
world:
  predicates: {e0: false, i0: true, i1: true}
  objects: {o0: [0, 3]}
events:
  - {at: 3, set: {e0: true}}
clock: {kind: virtual}
seed: 480
