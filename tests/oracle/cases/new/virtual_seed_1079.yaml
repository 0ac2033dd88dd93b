# oracle_test virtual seed 1079 (generator seed 1079): behaviors of r1: runtime [b0 b1 b2 b3 ], oracle [b0 b1 b2 b3 b5 ]; behaviors of r2: runtime [b0 b4 b5 ], oracle [b0 b4 ]; rounds: runtime 10, oracle 11; 
# random scenario, seed 1079
scenario: random_1079
task:
  task: random_1079
  tree: "(AND b0 (THEN b1 b2 b3) (THEN b4 b5))"
  behaviors:
    b0: {duration: 0.5, resources: [left_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    b1: {duration: 3, effects: ["p0"], resources: [left_arm, right_arm]}
    b2: {duration: 0.5, preconditions: ["p0"]}
    b3: {duration: 2, resources: [right_arm]}
    b4: {duration: 2, preconditions: ["i0"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 4}
    b5: {duration: 1.5, preconditions: ["e0"], effects: ["p1"], suitability: 0.5}
robots:
  - {id: r1, capabilities: [lift], position: [2, 6], speed: 2}
  - {id: r2, capabilities: [arm], position: [1, 2], speed: 2}
  - {id: r3, capabilities: [arm, camera], position: [1, 0]}
  - {id: r4, capabilities: [arm, camera, lift], position: [6, 5], speed: 2}
world:
  predicates: {e0: false, i0: true}
  objects: {o0: [5, 4]}
events:
  - {at: 2, set: {e0: true}}
clock: {kind: virtual}
seed: 1079
