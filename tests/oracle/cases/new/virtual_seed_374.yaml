# oracle_test virtual seed 374 (generator seed 374): makespan: runtime 6, oracle 7.5; behaviors of r1: runtime [b0 b1 b11 b12 b2 b3 b8 b9 ], oracle [b0 b1 b12 b2 b3 b8 b9 ]; behaviors of r2: runtime [b9 ], oracle [b10 b9 ]; rounds: runtime 20, oracle 21; 
# random scenario, seed 374
scenario: random_374
task:
  task: random_374
  tree: "(WHILE (AND (WHILE (THEN b0 b1 b2) b3) (AND b4 b5 b6 b7) (THEN (AND b8 b9) (OR b10 b11)) (AND b12 b13 b14)) b9)"
  goals: {"0.0.0": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 2, effects: ["p0"]}
    b1: {duration: 0.5}
    b2: {duration: 0.5, effects: ["p1"], resources: [left_arm, right_arm]}
    b3: {duration: 3, preconditions: ["e0"], effects: ["p2"]}
    b4: {duration: 0.5, preconditions: ["e0"]}
    b5: {duration: 0.5, resources: [body, left_arm]}
    b6: {duration: 0.5}
    b7: {duration: 1, preconditions: ["i0"], effects: ["p3"], resources: [body, right_arm], capabilities: [arm]}
    b8: {duration: 3, resources: [right_arm]}
    b9: {duration: 3}
    b10: {duration: 3, preconditions: ["e0"], capabilities: [arm]}
    b11: {duration: 3, effects: ["p4"]}
    b12: {duration: 3, effects: ["p5"], resources: [left_arm]}
    b13: {duration: 0.5, capabilities: [arm]}
    b14: {duration: 3, collaboration: joint, min_agents: 2, max_agents: 3, suitability: 0.5}
robots:
  - {id: r1, capabilities: [camera], speed: 2}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3, capabilities: [lift]}
  - {id: r4}
  - {id: r5, capabilities: [arm]}
  - {id: r6, capabilities: [arm], speed: 0.5}
  - {id: r7, capabilities: [arm, lift], speed: 0.5}
world:
  predicates: {e0: false, i0: true}
events:
  - {at: 1, set: {e0: true}}
clock: {kind: virtual}
seed: 374
