# oracle_test virtual seed 1966 (generator seed 1966): makespan: runtime 14.5, oracle 14; rounds: runtime 22, oracle 24; 
# random scenario, seed 1966
scenario: random_1966
task:
  task: random_1966
  tree: "(THEN (OR (THEN b0 b1) b2) b3 b4 (AND (AND b5 b6 b7 b8) (THEN b9 b10 b11 b12)))"
  goals: {"0.0": {name: g0, collaboration: joint}, "0.3": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, resources: [body, right_arm]}
    b1: {duration: 0.5, effects: ["p0"], resources: [right_arm]}
    b2: {duration: 1.5, resources: [right_arm], capabilities: [lift]}
    b3: {duration: 1, effects: ["p1"]}
    b4: {duration: 1.5, preconditions: ["e0"], capabilities: [lift]}
    b5: {duration: 1.5, preconditions: ["e1"], resources: [right_arm], suitability: 0.5}
    b6: {duration: 1}
    b7: {duration: 2, resources: [right_arm], capabilities: [lift]}
    b8: {duration: 3, preconditions: ["e1"], capabilities: [lift]}
    b9: {duration: 1, effects: ["p2"], capabilities: [lift]}
    b10: {duration: 3, preconditions: ["p1"], effects: ["p3"]}
    b11: {duration: 0.5, preconditions: ["e0"], effects: ["p4"], capabilities: [lift]}
    b12: {duration: 1.5, effects: ["p5"], resources: [left_arm, right_arm]}
robots:
  - {id: r1, capabilities: [lift]}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 4, set: {e0: true}}
  - {at: 5, set: {e1: true}}
clock: {kind: virtual}
seed: 1966
