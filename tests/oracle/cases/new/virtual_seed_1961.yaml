# oracle_test virtual seed 1961 (generator seed 1961): behaviors of r1: runtime [b10 b11 b13 b16 w14 ], oracle [b10 b11 b13 w14 ]; behaviors of r2: runtime [b12 b15 b17 w19 ], oracle [b12 b15 b16 b17 w19 ]; rounds: runtime 15, oracle 17; 
# random scenario, seed 1961
scenario: random_1961
task:
  task: random_1961
  tree: "(AND (OR (AND b0 (OR b1 b2 w3) (THEN b4 b5 b6 b7)) (OR (WHILE b8 m0) b9 (THEN b10 b11))) (THEN (AND b12 b13 w14) (THEN b15 b16 b17) (OR b18 w19 (THEN w20 b21))))"
  behaviors:
    b0: {duration: 2, preconditions: ["e0"], effects: ["p0"], suitability: 0.5}
    b1: {duration: 0.5, effects: ["p1"]}
    b2: {duration: 1, effects: ["p2"]}
    w3: {kind: condition, condition: i0, resources: [sensor]}
    b4: {duration: 2, preconditions: ["e0"], effects: ["p3"], collaboration: joint, min_agents: 2, max_agents: 2}
    b5: {duration: 1, effects: ["p4"], suitability: 2}
    b6: {duration: 3}
    b7: {duration: 2}
    b8: {duration: 3, effects: ["p5"], resources: [body, left_arm], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm], capabilities: [lift]}
    b9: {duration: 1.5, effects: ["h0"], capabilities: [camera, lift], object: o2}
    b10: {duration: 3, preconditions: ["i0"]}
    b11: {duration: 2, capabilities: [lift]}
    b12: {duration: 1.5, preconditions: ["e0"], effects: ["p6"], resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2, object: o1}
    b13: {duration: 1.5, preconditions: ["i0"], resources: [right_arm], object: o0}
    w14: {kind: condition, condition: i0, resources: [sensor]}
    b15: {duration: 3, effects: ["p7"]}
    b16: {duration: 0.5, effects: ["h0"], resources: [right_arm]}
    b17: {duration: 1.5, effects: ["p8"]}
    b18: {duration: 1.5, resources: [right_arm], object: o0}
    w19: {kind: condition, condition: e0, object: o2}
    w20: {kind: condition, condition: p6, capabilities: [lift, camera], object: o2}
    b21: {duration: 0.5, preconditions: ["e0", "!z2"], effects: ["p9"], capabilities: [lift, arm], object: o1}
robots:
  - {id: r1, capabilities: [arm, lift], position: [3, 6], speed: 0.5}
  - {id: r2, speed: 2}
  - {id: r3, capabilities: [camera, lift], position: [2, 2]}
world:
  predicates: {e0: false, i0: true}
  objects: {o0: [4, 1], o1: [0, 0], o2: [0, 1]}
events:
  - {at: 1, set: {e0: true}}
clock: {kind: virtual}
seed: 1961
