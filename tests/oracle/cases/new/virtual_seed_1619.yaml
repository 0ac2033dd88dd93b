# oracle_test virtual seed 1619 (generator seed 1619): makespan: runtime 8, oracle 7; behaviors of r1: runtime [b0 b1 b2 b3 b4 b5 b9 m0 w7 ], oracle [b0 b1 b4 b5 b9 m0 w7 ]; rounds: runtime 18, oracle 14; 
# random scenario, seed 1619
scenario: random_1619
task:
  task: random_1619
  tree: "(AND (AND b0 b1 (THEN b2 b3) b4) (AND (OR b5 b6) (WHILE w7 m0) (OR (THEN b6 b8) b9 b10) (WHILE b11 m1)))"
  behaviors:
    b0: {duration: 0.5, effects: ["p0"], resources: [right_arm]}
    b1: {duration: 2, preconditions: ["e0"]}
    b2: {duration: 1.5, effects: ["p1"], resources: [right_arm], suitability: 0.5}
    b3: {duration: 1, preconditions: ["e0"], suitability: 3}
    b4: {duration: 2, capabilities: [lift]}
    b5: {duration: 1, preconditions: ["e0"], capabilities: [lift]}
    b6: {duration: 1, effects: ["p2"], resources: [body, right_arm]}
    w7: {kind: condition, condition: e0, resources: [sensor], capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm]}
    b8: {duration: 1.5, resources: [right_arm]}
    b9: {duration: 2, preconditions: ["!z0"], effects: ["p3"], suitability: 3}
    b10: {duration: 0.5, effects: ["p4"], capabilities: [lift], suitability: 0.5}
    b11: {duration: 1.5, effects: ["p5"], resources: [body, right_arm], capabilities: [lift], failure_rate: 0.4, max_retries: 1}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [right_arm], capabilities: [lift], suitability: 0.5}
robots:
  - {id: r1, capabilities: [lift]}
world:
  predicates: {e0: false}
events:
  - {at: 0.5, set: {e0: true}}
clock: {kind: virtual}
seed: 1619
