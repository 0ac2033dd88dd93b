# oracle_test virtual seed 233 (generator seed 233): makespan: runtime 20.5, oracle 22; behaviors of r1: runtime [b1 b2 b4 b5 b6 ], oracle [b1 b2 b3 b4 b5 b6 ]; behaviors of r4: runtime [b0 b11 b3 ], oracle [b0 b11 ]; 
# random scenario, seed 233
scenario: random_233
task:
  task: random_233
  tree: "(AND b0 (THEN (THEN b1 b2 b3) (THEN b4 b5) (AND b6 b7)) (AND (AND b8 (AND b9 b10 b11)) b12))"
  goals: {"0.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2, effects: ["p0"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3}
    b1: {duration: 1.5, preconditions: ["!z0"], resources: [body, right_arm], capabilities: [camera]}
    b2: {duration: 0.5, capabilities: [camera]}
    b3: {duration: 1.5, preconditions: ["e0"], effects: ["p1"], resources: [left_arm]}
    b4: {duration: 1.5, suitability: 0.5}
    b5: {duration: 3, effects: ["p2"], resources: [left_arm]}
    b6: {duration: 3, suitability: 3}
    b7: {duration: 3, preconditions: ["p2"], effects: ["p3"]}
    b8: {duration: 1, preconditions: ["e0"], effects: ["p4"], resources: [body, right_arm], capabilities: [camera]}
    b9: {duration: 1, preconditions: ["e0"], suitability: 0.5}
    b10: {duration: 0.5, capabilities: [arm]}
    b11: {duration: 2, preconditions: ["e1", "!z2"], capabilities: [camera], suitability: 0.5}
    b12: {duration: 0.5, preconditions: ["e0"], resources: [body, left_arm]}
robots:
  - {id: r1, capabilities: [camera], position: [4, 2], speed: 0.5}
  - {id: r2, capabilities: [arm, camera, lift], position: [3, 1], suitability: {b7: 2}}
  - {id: r3, capabilities: [camera], position: [4, 4]}
  - {id: r4, capabilities: [arm, camera], position: [2, 5]}
  - {id: r5, capabilities: [arm, lift], position: [3, 5]}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 3, set: {e0: true}}
  - {at: 3, set: {e1: true}}
clock: {kind: virtual}
seed: 233
