# oracle_test virtual seed 728 (generator seed 728): makespan: runtime 10.75, oracle 8.75; behaviors of r2: runtime [b17 b7 w0 ], oracle [b13 b17 b7 w0 ]; behaviors of r3: runtime [b10 b12 b13 b16 b17 b7 b7 ], oracle [b10 b12 b16 b17 b7 b7 ]; 
# random scenario, seed 728
scenario: random_728
task:
  task: random_728
  tree: "(AND (THEN (OR w0 (THEN b1 w2)) (THEN b3 b4 b5) (AND b5 w6) b1) (WHILE (WHILE (THEN b7 w8) m0) b9) (THEN (THEN b10 b11 b12 b13) (AND b14 b7 b15 b16)) b17)"
  goals: {"0.0": {name: g0, collaboration: exclusive}, "0.0.1": {name: g1, collaboration: joint}, "0.1.0.0": {name: g2, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: e0, capabilities: [camera]}
    b1: {duration: 2, capabilities: [camera]}
    w2: {kind: condition, condition: e0, resources: [sensor], capabilities: [arm]}
    b3: {duration: 1.5, collaboration: joint, min_agents: 2, max_agents: 2, suitability: 3}
    b4: {duration: 1, preconditions: ["i0"]}
    b5: {duration: 3, suitability: 2}
    w6: {kind: condition, condition: i1}
    b7: {duration: 0.5, effects: ["p0"], collaboration: joint, min_agents: 3, max_agents: 3}
    w8: {kind: condition, condition: p0}
    m0: {kind: maintain, condition: h0, duration: 0.5}
    b9: {duration: 3, resources: [right_arm]}
    b10: {duration: 0.5, preconditions: ["i0"], capabilities: [arm]}
    b11: {duration: 1, resources: [left_arm], capabilities: [lift]}
    b12: {duration: 1, preconditions: ["e0"], collaboration: joint, min_agents: 2, max_agents: 3, capabilities: [arm]}
    b13: {duration: 2, preconditions: ["e0"], effects: ["p1"], resources: [left_arm, right_arm], capabilities: [arm]}
    b14: {duration: 1, preconditions: ["p1"], effects: ["p2"], resources: [body, right_arm]}
    b15: {duration: 1, suitability: 0.5}
    b16: {duration: 0.5, effects: ["!h0"], capabilities: [arm]}
    b17: {duration: 3, preconditions: ["i0"], effects: ["h0"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 4, max_agents: 4}
robots:
  - {id: r1, speed: 2}
  - {id: r2, capabilities: [arm, camera]}
  - {id: r3, capabilities: [arm, camera], speed: 0.5}
  - {id: r4, capabilities: [arm, camera, lift]}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 3, set: {e0: true}}
  - {at: 3, set: {h0: false}}
clock: {kind: virtual}
seed: 728
