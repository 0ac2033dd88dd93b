# oracle_test virtual seed 1551 (generator seed 1551): makespan: runtime 7.75, oracle 6.25; behaviors of r1: runtime [b1 b10 b13 b14 b7 b8 w2 w9 ], oracle [b10 b13 b14 b6 b7 b8 w2 w9 ]; behaviors of r2: runtime [b1 b12 b14 b4 b6 w5 ], oracle [b1 b1 b12 b14 b4 w5 ]; rounds: runtime 24, oracle 23; 
# random scenario, seed 1551
scenario: random_1551
task:
  task: random_1551
  tree: "(THEN (AND (OR b0 b1 w2 b3) b4) (AND (THEN w5 b1 b6) b7 (THEN b8 b1)) (AND (AND w9 (OR b10 b11) b12) b13 b14))"
  goals: {"0.0.0": {name: g0, collaboration: joint}, "0.2": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 3, preconditions: ["e1"]}
    b1: {duration: 0.5}
    w2: {kind: condition, condition: e1, suitability: 3}
    b3: {duration: 3, effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 2, failure_rate: 0.6, max_retries: 0}
    b4: {duration: 1, effects: ["p1"], failure_rate: 0.2, max_retries: 1}
    w5: {kind: condition, condition: e1, capabilities: [arm]}
    b6: {duration: 3}
    b7: {duration: 1, resources: [left_arm]}
    b8: {duration: 1, effects: ["p2"], capabilities: [lift]}
    w9: {kind: condition, condition: p2, capabilities: [lift], suitability: 2}
    b10: {duration: 3, effects: ["p3"]}
    b11: {duration: 1.5, effects: ["p4"], capabilities: [lift], failure_rate: 0.6, max_retries: 0}
    b12: {duration: 1.5, effects: ["p5"], failure_rate: 0.4, max_retries: 2}
    b13: {duration: 1.5, preconditions: ["!z1"], suitability: 2}
    b14: {duration: 0.5, collaboration: joint, min_agents: 2, max_agents: 2, failure_rate: 0.2, max_retries: 2}
robots:
  - {id: r1, capabilities: [lift], speed: 2, suitability: {b8: 2}}
  - {id: r2, capabilities: [arm], suitability: {b14: 2}}
world:
  predicates: {e0: false, e1: false, i0: true}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 2, set: {e0: true}}
clock: {kind: virtual}
seed: 1551
