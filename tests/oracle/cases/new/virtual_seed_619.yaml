# oracle_test virtual seed 619 (generator seed 619): behaviors of r1: runtime [b2 b3 b4 w6 ], oracle [b2 b3 w6 ]; behaviors of r2: runtime [b8 b9 w7 ], oracle [b2 b8 b9 w7 ]; behaviors of r3: runtime [b0 b2 ], oracle [b0 b4 b5 ]; behaviors of r4: runtime [b1 b5 ], oracle [b1 ]; rounds: runtime 19, oracle 21; 
# random scenario, seed 619
scenario: random_619
task:
  task: random_619
  tree: "(AND (AND (AND b0 b1) b2) (THEN b3 b4 b5) (THEN w6 w7 (THEN b8 b9)))"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, preconditions: ["i0", "!z2"], capabilities: [camera, lift]}
    b1: {duration: 2, preconditions: ["e0"], effects: ["p0"]}
    b2: {duration: 3, preconditions: ["e1"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [lift], failure_rate: 0.6, max_retries: 1}
    b3: {duration: 3}
    b4: {duration: 2}
    b5: {duration: 1, preconditions: ["i1"], capabilities: [camera]}
    w6: {kind: condition, condition: i0, resources: [sensor]}
    w7: {kind: condition, condition: i0, resources: [sensor]}
    b8: {duration: 1.5, effects: ["p1"], resources: [left_arm, right_arm]}
    b9: {duration: 1, capabilities: [lift], suitability: 3}
robots:
  - {id: r1, capabilities: [lift], position: [4, 6]}
  - {id: r2, capabilities: [lift], position: [6, 6], suitability: {b8: 2}}
  - {id: r3, capabilities: [camera, lift], position: [2, 3], speed: 2}
  - {id: r4, capabilities: [arm, camera], position: [0, 2]}
  - {id: r5, capabilities: [camera, lift], position: [5, 1], speed: 2}
  - {id: r6, position: [1, 5]}
  - {id: r7, capabilities: [lift], position: [0, 4], speed: 2, suitability: {b9: 0.5}}
  - {id: r8, capabilities: [camera, lift], position: [2, 5]}
world:
  predicates: {e0: false, e1: false, i0: true, i1: true}
events:
  - {at: 3, set: {e0: true}}
  - {at: 3, set: {e1: true}}
clock: {kind: virtual}
seed: 619
