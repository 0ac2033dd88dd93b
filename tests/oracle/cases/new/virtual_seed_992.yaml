# oracle_test virtual seed 992 (generator seed 992): makespan: runtime 6.5, oracle 5; behaviors of r3: runtime [b4 b5 w3 ], oracle [b5 w3 ]; rounds: runtime 11, oracle 9; 
# random scenario, seed 992
scenario: random_992
task:
  task: random_992
  tree: "(WHILE (AND (AND (THEN b0 b1 b2) (THEN w3 b4)) (AND b5 (WHILE b6 m0) b7) (WHILE b8 m1)) m2)"
  goals: {"0.0": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 1, preconditions: ["!z1"], effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 2}
    b1: {duration: 1, preconditions: ["p0"], effects: ["p1"], capabilities: [arm]}
    b2: {duration: 1.5}
    w3: {kind: condition, condition: e0}
    b4: {duration: 3, preconditions: ["e0"]}
    b5: {duration: 1}
    b6: {duration: 2, preconditions: ["e0"], effects: ["p2"], resources: [body, left_arm], capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [right_arm], capabilities: [arm]}
    b7: {duration: 1.5, preconditions: ["e0"], resources: [body, right_arm], capabilities: [lift], suitability: 3}
    b8: {duration: 3, effects: ["!h0"]}
    m1: {kind: maintain, condition: h1, duration: 3, capabilities: [arm]}
    m2: {kind: maintain, condition: h2, duration: 1.5, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm, lift], speed: 0.5}
  - {id: r2, capabilities: [camera, lift], speed: 2}
  - {id: r3, capabilities: [arm, camera], speed: 2, suitability: {b5: 2}}
world:
  predicates: {e0: false}
events:
  - {at: 2, set: {h2: false}}
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 992
