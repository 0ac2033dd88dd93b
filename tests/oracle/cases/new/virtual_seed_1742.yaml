# oracle_test virtual seed 1742 (generator seed 1742): behaviors of r1: runtime [b0 b12 b13 b4 b6 b7 b8 b9 ], oracle [b0 b12 b13 b4 b6 b7 b9 ]; behaviors of r2: runtime [b1 b10 b11 b2 b3 b5 b6 b9 ], oracle [b1 b10 b11 b2 b3 b5 b6 b8 b9 ]; rounds: runtime 22, oracle 24; 
# random scenario, seed 1742
scenario: random_1742
task:
  task: random_1742
  tree: "(AND (THEN b0 b1 b2 b3) (THEN b4 (AND b5 b6 b7 b8)) b9 (AND b10 b11 (AND b12 b13)))"
  goals: {"0.1.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 3, resources: [body, left_arm], capabilities: [camera]}
    b1: {duration: 2, resources: [left_arm], capabilities: [lift]}
    b2: {duration: 3, resources: [left_arm], capabilities: [arm]}
    b3: {duration: 3, preconditions: ["i0"], effects: ["p0"], capabilities: [arm]}
    b4: {duration: 2, effects: ["p1"], resources: [right_arm], capabilities: [camera]}
    b5: {duration: 1, preconditions: ["p1"], effects: ["p2"], resources: [left_arm], capabilities: [camera]}
    b6: {duration: 1, preconditions: ["e0"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b7: {duration: 1, preconditions: ["e0"], resources: [body, right_arm]}
    b8: {duration: 0.5}
    b9: {duration: 0.5, collaboration: joint, min_agents: 2, max_agents: 2}
    b10: {duration: 2, preconditions: ["e0"]}
    b11: {duration: 1.5}
    b12: {duration: 1, preconditions: ["e0"], effects: ["p3"], resources: [body, right_arm]}
    b13: {duration: 1.5, effects: ["p4"]}
robots:
  - {id: r1, capabilities: [camera]}
  - {id: r2, capabilities: [arm, camera, lift], speed: 0.5}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 2, set: {e0: true}}
clock: {kind: virtual}
seed: 1742
