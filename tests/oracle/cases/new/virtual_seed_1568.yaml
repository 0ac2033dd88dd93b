# oracle_test virtual seed 1568 (generator seed 1568): makespan: runtime 5, oracle 8; behaviors of r2: runtime [b1 b6 m0 w0 ], oracle [b1 b2 b6 m0 w0 ]; rounds: runtime 7, oracle 11; 
# random scenario, seed 1568
scenario: random_1568
task:
  task: random_1568
  tree: "(AND w0 (THEN b1 b2) (OR (AND b3 b4) b2) (THEN (WHILE (OR b5 b6) m0) b7))"
  goals: {"0": {name: g0, collaboration: exclusive}}
  behaviors:
    w0: {kind: condition, condition: i0, capabilities: [camera], suitability: 3}
    b1: {duration: 1.5, capabilities: [camera]}
    b2: {duration: 2}
    b3: {duration: 2, preconditions: ["i0"], effects: ["p0"]}
    b4: {duration: 3, resources: [body, left_arm], capabilities: [arm], suitability: 2}
    b5: {duration: 3, effects: ["p1"], resources: [body, left_arm], capabilities: [arm]}
    b6: {duration: 0.5, effects: ["p2"]}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [right_arm]}
    b7: {duration: 1.5, preconditions: ["e0"], effects: ["p3"], capabilities: [arm]}
robots:
  - {id: r1, speed: 2}
  - {id: r2, capabilities: [arm, camera], speed: 0.5}
  - {id: r3, capabilities: [arm], speed: 2, suitability: {w0: 2}}
  - {id: r4, capabilities: [camera]}
  - {id: r5, capabilities: [arm, camera], speed: 2}
world:
  predicates: {e0: false, h0: true, i0: true}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 1568
