# oracle_test virtual seed 156 (generator seed 156): behaviors of r1: runtime [b10 b14 b5 b7 b8 w9 ], oracle [b10 b5 b7 b8 w9 ]; behaviors of r2: runtime [b12 b3 b4 w11 ], oracle [b12 b14 b3 b4 w11 ]; rounds: runtime 15, oracle 17; 
# random scenario, seed 156
scenario: random_156
task:
  task: random_156
  tree: "(AND (OR (THEN b0 b1 b2) b3) (AND b4 b5) (THEN b6 b7 b8 w9) (THEN (THEN b10 w11 b12) (OR b13 b14 b15)))"
  goals: {"0": {name: g0, collaboration: joint}, "0.3.1": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, effects: ["p0"]}
    b1: {duration: 2, effects: ["p1"], resources: [body, left_arm]}
    b2: {duration: 3, preconditions: ["p0", "!z2"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 4, max_agents: 5}
    b3: {duration: 1, resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 3, capabilities: [lift]}
    b4: {duration: 2}
    b5: {duration: 2, resources: [right_arm]}
    b6: {duration: 1.5, capabilities: [camera]}
    b7: {duration: 2, suitability: 2}
    b8: {duration: 3}
    w9: {kind: condition, condition: e1}
    b10: {duration: 3, effects: ["p2"]}
    w11: {kind: condition, condition: p2, suitability: 0.5}
    b12: {duration: 1.5, effects: ["p3"], resources: [body, right_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    b13: {duration: 1.5, preconditions: ["!z1"], effects: ["p4"], resources: [body, left_arm], capabilities: [arm]}
    b14: {duration: 1.5, effects: ["p5"], resources: [right_arm]}
    b15: {duration: 3, effects: ["p6"], resources: [body, left_arm], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [lift]}
  - {id: r2, capabilities: [lift]}
  - {id: r3, capabilities: [arm], speed: 0.5}
  - {id: r4, capabilities: [camera, lift], speed: 0.5}
  - {id: r5, speed: 2}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 2, set: {e1: true}}
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 156
