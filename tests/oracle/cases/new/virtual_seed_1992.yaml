# oracle_test virtual seed 1992 (generator seed 1992): makespan: runtime 4.5, oracle 5; behaviors of r1: runtime [b0 b11 b12 b6 m0 w13 ], oracle [b0 b12 b6 m0 ]; behaviors of r2: runtime [b4 b5 ], oracle [b11 b4 b5 w13 ]; 
# random scenario, seed 1992
scenario: random_1992
task:
  task: random_1992
  tree: "(WHILE (THEN (OR b0 b1 b2 b3) (AND b4 b5) (OR b6 b7) (OR (AND b8 b9 b10) (THEN b11 b12 w13))) m0)"
  goals: {"0.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1}
    b1: {duration: 0.5, effects: ["p0"], resources: [left_arm], suitability: 0.5}
    b2: {duration: 1.5, preconditions: ["i1"], collaboration: joint, min_agents: 3, max_agents: 4}
    b3: {duration: 2}
    b4: {duration: 0.5, effects: ["p1"]}
    b5: {duration: 2, resources: [left_arm]}
    b6: {duration: 1.5, effects: ["p2"], resources: [left_arm]}
    b7: {duration: 2, preconditions: ["i1"], effects: ["p3"]}
    b8: {duration: 3, resources: [right_arm], capabilities: [camera]}
    b9: {duration: 3, preconditions: ["i0"]}
    b10: {duration: 3, resources: [body, right_arm]}
    b11: {duration: 1, preconditions: ["e0"]}
    b12: {duration: 1, resources: [body, left_arm]}
    w13: {kind: condition, condition: p1}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [right_arm]}
robots:
  - {id: r1, capabilities: [arm, camera, lift], speed: 2}
  - {id: r2, capabilities: [lift], suitability: {b10: 0.5}}
  - {id: r3}
  - {id: r4, capabilities: [camera], speed: 2}
world:
  predicates: {e0: false, i0: true, i1: true}
events:
  - {at: 0.5, set: {e0: true}}
clock: {kind: virtual}
seed: 1992
