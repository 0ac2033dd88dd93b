# oracle_test virtual seed 237 (generator seed 237): makespan: runtime 4, oracle 6; behaviors of r1: runtime [b0 b1 b3 ], oracle [b0 b1 b1 b3 b5 b6 ]; behaviors of r3: runtime [b1 b4 b5 b6 ], oracle [b4 ]; rounds: runtime 16, oracle 15; 
# random scenario, seed 237
scenario: random_237
task:
  task: random_237
  tree: "(AND (AND b0 b1 b2 b3) (THEN b4 b1 (AND b5 b6)) (THEN b6 b7 b8 b9))"
  goals: {"0.0": {name: g0, collaboration: exclusive}, "0.2": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, preconditions: ["i1"], capabilities: [camera], suitability: 0.5}
    b1: {duration: 0.5, resources: [left_arm], capabilities: [lift, camera], suitability: 3}
    b2: {duration: 1, preconditions: ["i1"], capabilities: [arm], suitability: 0.5}
    b3: {duration: 0.5}
    b4: {duration: 2, preconditions: ["i1"], effects: ["p0"], resources: [left_arm]}
    b5: {duration: 1, effects: ["p1"], suitability: 2}
    b6: {duration: 1.5, effects: ["p2"], resources: [left_arm, right_arm]}
    b7: {duration: 1, preconditions: ["i1"], effects: ["p3"]}
    b8: {duration: 1, effects: ["p4"], resources: [left_arm], collaboration: joint, min_agents: 3, max_agents: 3}
    b9: {duration: 0.5, resources: [left_arm, right_arm], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [camera, lift], speed: 0.5}
  - {id: r2, capabilities: [arm, camera], speed: 2}
  - {id: r3, capabilities: [arm, camera, lift]}
world:
  predicates: {i0: true, i1: true}
clock: {kind: virtual}
seed: 237
