# oracle_test virtual seed 120 (generator seed 120): makespan: runtime 9, oracle 9.5; behaviors of r1: runtime [b1 b11 b5 b6 b7 b8 m0 ], oracle [b11 b5 b6 b7 b8 m0 ]; behaviors of r2: runtime [b0 b10 b7 b9 ], oracle [b0 b1 b10 b7 b9 ]; rounds: runtime 18, oracle 19; 
# random scenario, seed 120
scenario: random_120
task:
  task: random_120
  tree: "(AND (THEN b0 (WHILE b1 m0) (OR b2 b3)) (THEN (OR b4 b5) b6 (AND b7 b8) (AND b9 b10 b11)))"
  goals: {"0.0.2": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 2, resources: [body, right_arm]}
    b1: {duration: 2, effects: ["p0"]}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
    b2: {duration: 1, resources: [body, left_arm], capabilities: [arm]}
    b3: {duration: 2, effects: ["!h0"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 2}
    b4: {duration: 1, preconditions: ["i0"], effects: ["p1"]}
    b5: {duration: 2, effects: ["p2"], resources: [right_arm], suitability: 2}
    b6: {duration: 1, resources: [body, right_arm], failure_rate: 0.4, max_retries: 1}
    b7: {duration: 0.5, collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5, failure_rate: 0.2, max_retries: 0}
    b8: {duration: 1.5, capabilities: [arm], suitability: 3}
    b9: {duration: 0.5, preconditions: ["i0"], capabilities: [arm]}
    b10: {duration: 2, preconditions: ["i0"]}
    b11: {duration: 2, capabilities: [arm], suitability: 2}
robots:
  - {id: r1, capabilities: [arm]}
  - {id: r2, capabilities: [arm]}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 120
