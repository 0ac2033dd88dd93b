# oracle_test virtual seed 74 (generator seed 74): behaviors of r1: runtime [b0 b1 b13 b14 b15 b2 b5 w7 ], oracle [b0 b1 b13 b2 b3 b4 b5 w7 ]; behaviors of r2: runtime [b12 b5 b6 b8 m0 ], oracle [b12 b14 b15 b5 b6 b8 m0 ]; behaviors of r3: runtime [b3 b4 b5 ], oracle [b5 ]; rounds: runtime 25, oracle 26; 
# random scenario, seed 74
scenario: random_74
task:
  task: random_74
  tree: "(AND (THEN (THEN b0 b1 b2 b3) (AND (AND b4 b5) (WHILE b6 m0)) (OR w7 b8 b9 b10)) (AND (OR b11 b8) b12 b13 (THEN b14 b15)))"
  behaviors:
    b0: {duration: 1.5, preconditions: ["i1"], effects: ["p0"], suitability: 3}
    b1: {duration: 2, effects: ["p1"]}
    b2: {duration: 1, preconditions: ["p0"], capabilities: [lift], suitability: 3}
    b3: {duration: 0.5, preconditions: ["p0"], effects: ["p2"], resources: [body, right_arm]}
    b4: {duration: 3, effects: ["p3"], resources: [body, right_arm]}
    b5: {duration: 3, effects: ["p4"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 3, suitability: 2}
    b6: {duration: 0.5, preconditions: ["i0"], effects: ["p5"], failure_rate: 0.2, max_retries: 2}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], capabilities: [arm]}
    w7: {kind: condition, condition: p4, resources: [sensor]}
    b8: {duration: 3}
    b9: {duration: 3, capabilities: [lift]}
    b10: {duration: 1.5, effects: ["p6"], suitability: 0.5}
    b11: {duration: 1.5, capabilities: [lift], failure_rate: 0.6, max_retries: 1}
    b12: {duration: 2, preconditions: ["i0"], failure_rate: 0.2, max_retries: 2}
    b13: {duration: 1.5, resources: [right_arm], capabilities: [lift], suitability: 2}
    b14: {duration: 2, preconditions: ["e0"], effects: ["p7"], resources: [left_arm, right_arm]}
    b15: {duration: 1, effects: ["p8"]}
robots:
  - {id: r1, capabilities: [lift], position: [4, 2], suitability: {b12: 0.5}}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [camera, lift], position: [4, 4]}
world:
  predicates: {e0: false, h0: true, i0: true, i1: true}
events:
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 74
