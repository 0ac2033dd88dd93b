# oracle_test virtual seed 388 (generator seed 388): makespan: runtime 4.75, oracle 5; behaviors of r1: runtime [b0 b1 b14 b6 b7 b9 ], oracle [b0 b1 b14 b4 b7 b9 ]; behaviors of r2: runtime [b2 b4 ], oracle [b2 b6 ]; 
# random scenario, seed 388
scenario: random_388
task:
  task: random_388
  tree: "(AND (AND (WHILE b0 b1) b2) (OR b3 b3 b4 b5) (THEN (THEN b6 b7) (OR b8 b9 b10 b11)) (AND (WHILE w12 b13) b14))"
  behaviors:
    b0: {duration: 1.5, preconditions: ["i0"], effects: ["p0"], suitability: 2, object: o0}
    b1: {duration: 3}
    b2: {duration: 3, effects: ["p1"]}
    b3: {duration: 0.5, collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera], object: o0}
    b4: {duration: 0.5, effects: ["p2"], capabilities: [arm]}
    b5: {duration: 1, preconditions: ["i0"], effects: ["p3"], object: o0}
    b6: {duration: 1, capabilities: [camera], suitability: 0.5}
    b7: {duration: 1, preconditions: ["i1"], resources: [body, right_arm]}
    b8: {duration: 3, preconditions: ["i0"], effects: ["p4"], resources: [right_arm]}
    b9: {duration: 1, resources: [left_arm, right_arm]}
    b10: {duration: 1, resources: [left_arm, right_arm]}
    b11: {duration: 0.5, capabilities: [arm], suitability: 0.5}
    w12: {kind: condition, condition: i1, resources: [sensor], object: o0}
    b13: {duration: 1, preconditions: ["u5"], effects: ["p6"], collaboration: joint, min_agents: 2, max_agents: 2, object: o0}
    b14: {duration: 2, preconditions: ["i0"], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [arm, camera], position: [3, 2], speed: 2}
  - {id: r2, capabilities: [arm, camera], position: [4, 1]}
world:
  predicates: {i0: true, i1: true}
  objects: {o0: [1, 4]}
clock: {kind: virtual}
seed: 388
