# oracle_test dense seed 229 (generator seed 2000229): behaviors of r1: runtime [b0 m0 w1 ], oracle [b2 m0 w1 ]; behaviors of r2: runtime [b2 ], oracle [b0 ]; rounds: runtime 9, oracle 10; 
# random scenario, seed 2000229
scenario: random_2000229
task:
  task: random_2000229
  tree: "(AND (WHILE b0 m0) (THEN (THEN w1 b2) (THEN b3 b4)))"
  goals: {"0.1.0": {name: g0, collaboration: joint}, "0.1.1": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 3}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], suitability: 2, object: o0}
    w1: {kind: condition, condition: i0, resources: [sensor], capabilities: [arm], suitability: 2}
    b2: {duration: 3, effects: ["p0"]}
    b3: {duration: 2, effects: ["p1"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 4, max_agents: 5, object: o1, failure_rate: 0.4, max_retries: 0}
    b4: {duration: 1, effects: ["!h0"], capabilities: [arm, lift], suitability: 2, object: o1, failure_rate: 0.2, max_retries: 2}
robots:
  - {id: r1, capabilities: [arm], position: [1, 1]}
  - {id: r2, capabilities: [arm, camera, lift], position: [0, 0]}
  - {id: r3, capabilities: [arm]}
  - {id: r4, capabilities: [lift]}
  - {id: r5, capabilities: [lift], position: [4, 6], speed: 2}
world:
  predicates: {e0: false, i0: true}
  objects: {o0: [5, 3], o1: [1, 5]}
events:
  - {at: 2, set: {h0: false}}
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 2000229
