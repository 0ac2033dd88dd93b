# oracle_test virtual seed 1094 (generator seed 1094): behaviors of r1: runtime [b4 m0 w8 ], oracle [m0 w8 ]; behaviors of r3: runtime [b0 w1 ], oracle [b0 b4 w1 ]; 
# random scenario, seed 1094
scenario: random_1094
task:
  task: random_1094
  tree: "(WHILE (THEN b0 (OR w1 b2 b3) (AND b4 (THEN w5 b6) b7) w8) m0)"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.1": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, object: o0}
    w1: {kind: condition, condition: e0, suitability: 2, object: o0}
    b2: {duration: 3, preconditions: ["e1"], effects: ["p0"], suitability: 2}
    b3: {duration: 0.5, preconditions: ["e0"], effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2, object: o0}
    b4: {duration: 0.5, preconditions: ["e0"], resources: [body, right_arm]}
    w5: {kind: condition, condition: i1, resources: [sensor], suitability: 0.5}
    b6: {duration: 0.5}
    b7: {duration: 1, preconditions: ["i0"], resources: [right_arm]}
    w8: {kind: condition, condition: e0, resources: [sensor], capabilities: [camera]}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], capabilities: [lift]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [2, 1], speed: 2}
  - {id: r2, capabilities: [arm, camera], position: [4, 2]}
  - {id: r3, capabilities: [arm, camera], position: [3, 2]}
world:
  predicates: {e0: false, e1: false, i0: true, i1: true}
  objects: {o0: [3, 2]}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 1, set: {e0: true}}
clock: {kind: virtual}
seed: 1094
