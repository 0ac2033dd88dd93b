# oracle_test virtual seed 186 (generator seed 186): behaviors of r1: runtime [b10 b13 b14 ], oracle [b10 b14 ]; behaviors of r2: runtime [b14 b4 b9 m1 w8 ], oracle [b13 b14 b4 b9 m1 w8 ]; 
# random scenario, seed 186
scenario: random_186
task:
  task: random_186
  tree: "(AND (OR b0 b1) (OR (OR b2 b3) (OR b4 b5) (WHILE w6 m0)) (THEN (OR b7 w8) (AND b9 b10)) (WHILE (AND b11 b12 b13 b14) m1))"
  goals: {"0.0": {name: g0, collaboration: exclusive}, "0.2.0": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1, collaboration: joint, min_agents: 3, max_agents: 3}
    b1: {duration: 3, preconditions: ["e0"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 2, max_agents: 3, capabilities: [camera]}
    b2: {duration: 1.5, resources: [right_arm], suitability: 2}
    b3: {duration: 0.5, effects: ["p0"], capabilities: [camera]}
    b4: {duration: 0.5, effects: ["p1"], capabilities: [lift], suitability: 3}
    b5: {duration: 0.5, preconditions: ["e1"], resources: [body, left_arm], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [camera]}
    w6: {kind: condition, condition: e1, resources: [sensor], suitability: 3}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm], capabilities: [camera], suitability: 3}
    b7: {duration: 0.5, effects: ["p2"], capabilities: [camera]}
    w8: {kind: condition, condition: e1, resources: [sensor], capabilities: [camera]}
    b9: {duration: 3, preconditions: ["e1"], effects: ["p3"], capabilities: [camera], suitability: 2}
    b10: {duration: 0.5, preconditions: ["e1"], effects: ["p4"], resources: [left_arm]}
    b11: {duration: 0.5, effects: ["p5"], resources: [left_arm, right_arm]}
    b12: {duration: 1.5, suitability: 0.5}
    b13: {duration: 3, preconditions: ["e1"], effects: ["!h0"], resources: [right_arm]}
    b14: {duration: 1, resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 3, suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [camera]}
  - {id: r2, capabilities: [camera, lift]}
  - {id: r3, capabilities: [camera], speed: 2}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 1, set: {e1: true}}
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 186
