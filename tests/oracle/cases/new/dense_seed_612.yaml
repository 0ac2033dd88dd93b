# oracle_test dense seed 612 (generator seed 2000612): behaviors of r2: runtime [b5 ], oracle [b5 b8 ]; rounds: runtime 7, oracle 8; 
# random scenario, seed 2000612
scenario: random_2000612
task:
  task: random_2000612
  tree: "(WHILE (THEN (OR (AND b0 b1 b2 b3) b4 (OR b5 b6)) (AND (WHILE b7 m0) (THEN b8 w9 b10 b11))) m1)"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.1": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, resources: [left_arm, right_arm], suitability: 0.5, failure_rate: 0.2, max_retries: 1}
    b1: {duration: 3, effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm], failure_rate: 0.2, max_retries: 0}
    b2: {duration: 0.5, effects: ["p1"], resources: [body, left_arm]}
    b3: {duration: 1, collaboration: joint, min_agents: 3, max_agents: 4, capabilities: [arm], suitability: 3, failure_rate: 0.6, max_retries: 2}
    b4: {duration: 1.5}
    b5: {duration: 0.5, capabilities: [arm]}
    b6: {duration: 3, effects: ["p2"], resources: [left_arm, right_arm], suitability: 3, failure_rate: 0.6, max_retries: 0}
    b7: {duration: 1, suitability: 0.5}
    m0: {kind: maintain, condition: h0, duration: 3, suitability: 3}
    b8: {duration: 1.5, effects: ["p3", "!h0"], resources: [left_arm, right_arm], failure_rate: 0.6, max_retries: 1}
    w9: {kind: condition, condition: p3, capabilities: [camera], suitability: 3}
    b10: {duration: 1, preconditions: ["!z0"], effects: ["p4"], collaboration: joint, min_agents: 4, max_agents: 5, suitability: 2}
    b11: {duration: 0.5, resources: [right_arm], suitability: 0.5}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm], suitability: 0.5}
robots:
  - {id: r1, capabilities: [arm, lift], position: [4, 6]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [arm, camera], position: [4, 4]}
  - {id: r4, capabilities: [arm], position: [6, 2], speed: 0.5}
  - {id: r5, capabilities: [arm]}
clock: {kind: virtual}
seed: 2000612
