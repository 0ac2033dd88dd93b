# oracle_test virtual seed 1041 (generator seed 1041): behaviors of r1: runtime [b3 b4 b8 w2 ], oracle [b1 b3 b8 w2 ]; behaviors of r2: runtime [b0 b1 ], oracle [b0 b4 ]; 
# random scenario, seed 1041
scenario: random_1041
task:
  task: random_1041
  tree: "(AND (THEN b0 b1 w2) (THEN b3 b4) (OR b5 b6 b7 b8))"
  behaviors:
    b0: {duration: 3, preconditions: ["i1"], collaboration: joint, min_agents: 4, max_agents: 4}
    b1: {duration: 3, effects: ["p0"]}
    w2: {kind: condition, condition: p0, resources: [sensor], suitability: 2}
    b3: {duration: 1.5}
    b4: {duration: 1.5}
    b5: {duration: 3, preconditions: ["e0"], effects: ["p1"], collaboration: joint, min_agents: 4, max_agents: 4}
    b6: {duration: 3, preconditions: ["!z0"], resources: [body, left_arm]}
    b7: {duration: 1.5}
    b8: {duration: 1.5, resources: [body, right_arm], suitability: 3}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [lift]}
  - {id: r3, speed: 0.5}
  - {id: r4, capabilities: [lift]}
  - {id: r5, capabilities: [arm, camera, lift]}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 0.5, set: {e0: true}}
clock: {kind: virtual}
seed: 1041
