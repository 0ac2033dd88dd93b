# oracle_test virtual seed 425 (generator seed 425): makespan: runtime 3.75, oracle 4.25; behaviors of r1: runtime [b0 b2 b3 b4 m0 ], oracle [b0 b2 b4 m0 ]; behaviors of r2: runtime [b5 b6 w1 ], oracle [b3 b5 b6 w1 ]; rounds: runtime 13, oracle 14; 
# random scenario, seed 425
scenario: random_425
task:
  task: random_425
  tree: "(AND b0 (WHILE (WHILE (THEN w1 b2 b3) m0) b4) (AND b5 b6))"
  goals: {"0.1.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2}
    w1: {kind: condition, condition: i0, resources: [sensor]}
    b2: {duration: 3, effects: ["p0"], resources: [body, right_arm], capabilities: [arm, lift]}
    b3: {duration: 1, preconditions: ["p0"]}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm]}
    b4: {duration: 1.5, effects: ["p1"], resources: [left_arm, right_arm]}
    b5: {duration: 0.5, resources: [left_arm, right_arm]}
    b6: {duration: 1, effects: ["p2", "!h0"], resources: [left_arm, right_arm], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [arm, lift], speed: 2}
  - {id: r2, capabilities: [camera, lift]}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 425
