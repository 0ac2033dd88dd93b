# oracle_test virtual seed 1239 (generator seed 1239): behaviors of r1: runtime [b0 b1 b5 w4 ], oracle [b0 b5 w4 ]; behaviors of r2: runtime [b2 b3 b6 m0 ], oracle [b1 b2 b3 b6 m0 ]; rounds: runtime 15, oracle 14; 
# random scenario, seed 1239
scenario: random_1239
task:
  task: random_1239
  tree:
    - "(AND (THEN b0 (WHILE b1 m0)) (THEN b2 (THEN b3 w4) b5 b6))"
    - "b7"
  behaviors:
    b0: {duration: 3, effects: ["p0"]}
    b1: {duration: 0.5, effects: ["p1"], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], capabilities: [arm]}
    b2: {duration: 0.5, preconditions: ["i0"]}
    b3: {duration: 1, preconditions: ["!z0"], collaboration: joint, min_agents: 2, max_agents: 3}
    w4: {kind: condition, condition: i0}
    b5: {duration: 0.5, resources: [right_arm]}
    b6: {duration: 0.5, preconditions: ["i1"], resources: [body, left_arm], capabilities: [arm], suitability: 0.5}
    b7: {duration: 2}
robots:
  - {id: r1}
  - {id: r2, capabilities: [arm], position: [3, 2], suitability: {b0: 0.5}}
  - {id: r3, capabilities: [arm, camera], position: [2, 3]}
world:
  predicates: {h0: true, i0: true, i1: true}
clock: {kind: virtual}
seed: 1239
