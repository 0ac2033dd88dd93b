# oracle_test virtual seed 1074 (generator seed 1074): makespan: runtime 14.5, oracle 13; behaviors of r1: runtime [b0 b10 b11 b14 b17 b18 b3 b5 b6 b7 w12 ], oracle [b0 b10 b14 b17 b18 b3 b6 b7 b9 w12 ]; behaviors of r2: runtime [b1 b10 b11 b13 b15 b16 b2 b4 b7 b9 w8 ], oracle [b1 b10 b11 b11 b13 b15 b16 b2 b4 b5 b7 w8 ]; 
# random scenario, seed 1074
scenario: random_1074
task:
  task: random_1074
  tree: "(AND (THEN (AND b0 b1) (THEN b2 b3) b4 b5) b6 (THEN b7 w8 b9 b10) (THEN (AND b11 w12) (AND b13 b14 b15 b16) (THEN (THEN b17 b18) b11)))"
  goals: {"0.3.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2, preconditions: ["i1"], resources: [body, left_arm], suitability: 3}
    b1: {duration: 3}
    b2: {duration: 2, preconditions: ["!z2"], capabilities: [camera]}
    b3: {duration: 1.5, capabilities: [arm]}
    b4: {duration: 3, resources: [right_arm], capabilities: [camera], suitability: 2}
    b5: {duration: 1.5, resources: [left_arm]}
    b6: {duration: 1.5, preconditions: ["i0"], capabilities: [arm]}
    b7: {duration: 3, preconditions: ["e1"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5}
    w8: {kind: condition, condition: e1, resources: [sensor], capabilities: [camera]}
    b9: {duration: 1.5}
    b10: {duration: 3, resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b11: {duration: 3}
    w12: {kind: condition, condition: e0, resources: [sensor]}
    b13: {duration: 2, preconditions: ["i1"], effects: ["p0"]}
    b14: {duration: 1.5, effects: ["p1"], resources: [body, left_arm]}
    b15: {duration: 1, effects: ["p2"], resources: [left_arm, right_arm]}
    b16: {duration: 1, resources: [body, left_arm], capabilities: [camera]}
    b17: {duration: 2, resources: [body, left_arm]}
    b18: {duration: 2, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm], position: [3, 0]}
  - {id: r2, capabilities: [camera], position: [0, 2], speed: 2}
world:
  predicates: {e0: false, e1: false, i0: true, i1: true}
events:
  - {at: 1, set: {e0: true}}
  - {at: 3, set: {e1: true}}
clock: {kind: virtual}
seed: 1074
