# oracle_test virtual seed 1120 (generator seed 1120): behaviors of r2: runtime [b1 b12 b4 ], oracle [b1 b4 ]; behaviors of r3: runtime [b11 b2 b5 b6 b7 b8 ], oracle [b11 b12 b2 b5 b6 b7 b8 ]; 
# random scenario, seed 1120
scenario: random_1120
task:
  task: random_1120
  tree: "(AND (THEN (AND b0 b1 b2 w3) b4) (AND (THEN (AND b4 b5) b6 b7) (THEN b8 b9 (THEN b10 b11) b12)))"
  behaviors:
    b0: {duration: 3, effects: ["p0"]}
    b1: {duration: 3, capabilities: [arm], suitability: 0.5}
    b2: {duration: 1.5, preconditions: ["e0"], effects: ["p1"], resources: [body, left_arm]}
    w3: {kind: condition, condition: e0, resources: [sensor]}
    b4: {duration: 2, effects: ["p2"], resources: [body, right_arm]}
    b5: {duration: 0.5, preconditions: ["e0"], effects: ["p3"], object: o0}
    b6: {duration: 0.5, preconditions: ["!z1"], effects: ["p4"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 3}
    b7: {duration: 0.5, effects: ["p5"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5}
    b8: {duration: 1.5, object: o0}
    b9: {duration: 1.5, preconditions: ["e0"], effects: ["p6"], resources: [left_arm, right_arm], object: o0}
    b10: {duration: 0.5, preconditions: ["!z1"], effects: ["p7"], suitability: 2}
    b11: {duration: 1, effects: ["p8"], resources: [left_arm], suitability: 2}
    b12: {duration: 0.5, preconditions: ["p7"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 2}
robots:
  - {id: r1, capabilities: [arm], position: [0, 4], suitability: {b2: 0.5}}
  - {id: r2, capabilities: [arm], position: [1, 0]}
  - {id: r3, capabilities: [camera, lift], position: [3, 1], suitability: {b12: 0.5}}
world:
  predicates: {e0: false}
  objects: {o0: [6, 6]}
events:
  - {at: 1, set: {e0: true}}
clock: {kind: virtual}
seed: 1120
