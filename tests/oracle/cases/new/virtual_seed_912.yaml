# oracle_test virtual seed 912 (generator seed 912): outcome: runtime done, oracle failed; makespan: runtime 8, oracle 2; behaviors of r1: runtime [b9 w10 ], oracle []; behaviors of r2: runtime [b9 ], oracle []; behaviors of r4: runtime [b2 b4 b8 b9 m0 ], oracle [m0 ]; behaviors of r5: runtime [b6 b7 b9 ], oracle [b7 ]; rounds: runtime 18, oracle 10; 
# random scenario, seed 912
scenario: random_912
task:
  task: random_912
  tree: "(AND (OR b0 b1 (THEN (OR b2 b3) b4) (WHILE b5 m0)) (THEN (AND b6 b7) (THEN b8 b9 w10)))"
  behaviors:
    b0: {duration: 1.5}
    b1: {duration: 0.5, preconditions: ["u0"], effects: ["p1"], resources: [left_arm]}
    b2: {duration: 1, suitability: 3, object: o0}
    b3: {duration: 1, preconditions: ["u2"], effects: ["p3"], collaboration: joint, min_agents: 4, max_agents: 5, suitability: 3, object: o1}
    b4: {duration: 1.5, preconditions: ["!z0"], effects: ["p4"], object: o0}
    b5: {duration: 3, preconditions: ["!z0"], collaboration: joint, min_agents: 3, max_agents: 4, failure_rate: 0.4, max_retries: 0}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [right_arm]}
    b6: {duration: 1, effects: ["!h0"], capabilities: [lift], failure_rate: 0.6, max_retries: 1}
    b7: {duration: 1, resources: [body, left_arm], capabilities: [lift], object: o0}
    b8: {duration: 1, effects: ["p5"], object: o0}
    b9: {duration: 3, preconditions: ["p5"], effects: ["p6"], resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 4, suitability: 3}
    w10: {kind: condition, condition: p5, resources: [sensor], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [arm, camera], position: [6, 6], speed: 2}
  - {id: r2, capabilities: [camera], position: [5, 0]}
  - {id: r3, capabilities: [arm, camera], position: [2, 6]}
  - {id: r4, capabilities: [lift]}
  - {id: r5, capabilities: [camera, lift], position: [5, 1], speed: 2}
  - {id: r6, capabilities: [arm, lift], position: [4, 4], speed: 0.5}
world:
  objects: {o0: [3, 0], o1: [5, 2]}
clock: {kind: virtual}
seed: 912
