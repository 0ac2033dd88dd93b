# oracle_test virtual seed 482 (generator seed 482): behaviors of r1: runtime [b0 b4 b5 b7 b8 ], oracle [b0 b1 b3 b4 b5 b7 b8 ]; behaviors of r2: runtime [b1 b2 b2 b3 b5 b6 ], oracle [b2 b2 b5 b6 ]; rounds: runtime 17, oracle 16; 
# random scenario, seed 482
scenario: random_482
task:
  task: random_482
  tree: "(AND (AND b0 b1 (THEN b2 b3)) (AND b4 (AND b5 b6)) (THEN b7 b2 b8))"
  goals: {"0.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1, resources: [left_arm]}
    b1: {duration: 0.5, resources: [body, right_arm]}
    b2: {duration: 0.5}
    b3: {duration: 0.5, effects: ["p0"]}
    b4: {duration: 3, preconditions: ["e0"], capabilities: [camera], suitability: 2}
    b5: {duration: 0.5, preconditions: ["i0"], effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2}
    b6: {duration: 1, effects: ["p2"], capabilities: [arm]}
    b7: {duration: 3, preconditions: ["i0"], effects: ["p3"]}
    b8: {duration: 1.5, effects: ["p4"], capabilities: [camera], suitability: 0.5}
robots:
  - {id: r1, capabilities: [camera], speed: 2, suitability: {b2: 0.5}}
  - {id: r2, capabilities: [arm, camera, lift]}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 482
