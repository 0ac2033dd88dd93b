# oracle_test dense seed 125 (generator seed 2000125): behaviors of r1: runtime [b1 b2 b3 b4 b6 ], oracle [b1 b2 b4 b6 ]; behaviors of r4: runtime [b0 b5 m1 ], oracle [b0 b3 b5 m1 ]; rounds: runtime 19, oracle 20; 
# random scenario, seed 2000125
scenario: random_2000125
task:
  task: random_2000125
  tree: "(AND (WHILE (THEN b0 (WHILE b1 m0) b2 (THEN b3 b4 b5)) m1) b6)"
  goals: {"0.0.0": {name: g0, collaboration: joint}, "0.0.0.1": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1, suitability: 2, failure_rate: 0.2, max_retries: 2}
    b1: {duration: 2, resources: [body, left_arm], suitability: 0.5}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], capabilities: [arm], suitability: 2}
    b2: {duration: 0.5, resources: [left_arm, right_arm]}
    b3: {duration: 2, resources: [body, right_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    b4: {duration: 3, preconditions: ["e0"], capabilities: [camera], suitability: 0.5}
    b5: {duration: 1, preconditions: ["e0"], effects: ["p0"], resources: [right_arm], capabilities: [arm], suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm], capabilities: [arm], suitability: 0.5}
    b6: {duration: 1, effects: ["p1"], suitability: 2, failure_rate: 0.2, max_retries: 2}
robots:
  - {id: r1, capabilities: [camera], speed: 2, suitability: {b6: 2}}
  - {id: r2, capabilities: [camera], speed: 2}
  - {id: r3, capabilities: [camera]}
  - {id: r4, capabilities: [arm, camera], speed: 0.5}
  - {id: r5, capabilities: [arm], speed: 0.5, suitability: {b4: 0.5}}
world:
  predicates: {e0: false}
events:
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 2000125
