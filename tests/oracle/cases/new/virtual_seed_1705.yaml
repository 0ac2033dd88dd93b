# oracle_test virtual seed 1705 (generator seed 1705): makespan: runtime 9.5, oracle 8; behaviors of r1: runtime [b11 b14 b15 b17 b18 b4 b6 ], oracle [b11 b13 b14 b15 b17 b18 b4 b6 ]; behaviors of r3: runtime [b10 b13 b14 b6 b8 ], oracle [b10 b14 b6 b8 ]; rounds: runtime 28, oracle 32; 
# random scenario, seed 1705
scenario: random_1705
task:
  task: random_1705
  tree: "(AND (AND (THEN b0 (OR b1 b2) b3) (THEN b4 b5 b6) (WHILE (THEN b7 b8 b9 b10) m0)) (THEN (THEN b11 b12 b13) (THEN b14 b15) (AND b16 b17 b18)))"
  goals: {"0.0.2.0": {name: g0, collaboration: joint}, "0.1.0": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 2, preconditions: ["u0"], effects: ["p1"], resources: [body, left_arm]}
    b1: {duration: 3, capabilities: [lift]}
    b2: {duration: 0.5, collaboration: joint, min_agents: 2, max_agents: 2}
    b3: {duration: 1, preconditions: ["p1"], effects: ["p2"]}
    b4: {duration: 3, effects: ["p3"], resources: [left_arm, right_arm]}
    b5: {duration: 2, preconditions: ["p3"], capabilities: [lift]}
    b6: {duration: 0.5, preconditions: ["p3"], collaboration: joint, min_agents: 3, max_agents: 3}
    b7: {duration: 1, resources: [right_arm]}
    b8: {duration: 1, resources: [right_arm], capabilities: [lift]}
    b9: {duration: 0.5, effects: ["p4"], resources: [left_arm]}
    b10: {duration: 1.5, effects: ["p5"], capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 1}
    b11: {duration: 1.5}
    b12: {duration: 1.5, effects: ["p6", "!h0"], resources: [right_arm]}
    b13: {duration: 2}
    b14: {duration: 1, preconditions: ["p6"], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm]}
    b15: {duration: 1, effects: ["!h0"]}
    b16: {duration: 3, preconditions: ["u7"]}
    b17: {duration: 1.5, preconditions: ["p6"], resources: [left_arm, right_arm], suitability: 3}
    b18: {duration: 1, capabilities: [arm]}
robots:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [lift], speed: 2}
  - {id: r3, capabilities: [arm, lift]}
events:
  - {at: 2.5, set: {h0: true}}
clock: {kind: virtual}
seed: 1705
