# oracle_test dense seed 846 (generator seed 2000846): behaviors of r1: runtime [b0 b0 b2 m0 m1 w3 ], oracle [b0 b0 m0 m1 w3 ]; behaviors of r2: runtime [b0 ], oracle [b0 b2 ]; 
# random scenario, seed 2000846
scenario: random_2000846
task:
  task: random_2000846
  tree: "(OR (THEN b0 (OR b0 b1) (WHILE (THEN b0 b2) m0)) (THEN (WHILE (AND w3 b4) m1) (THEN b5 b6 b7 w8) b9))"
  goals: {"0.0.2": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 0.5, resources: [left_arm], suitability: 0.5}
    b1: {duration: 1.5, preconditions: ["e0"], effects: ["p0"], resources: [body, left_arm], suitability: 3, failure_rate: 0.6, max_retries: 1}
    b2: {duration: 3, capabilities: [arm]}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [right_arm], suitability: 0.5}
    w3: {kind: condition, condition: i0, capabilities: [arm]}
    b4: {duration: 0.5, preconditions: ["i0"], effects: ["p1"], failure_rate: 0.2, max_retries: 0}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm]}
    b5: {duration: 2, resources: [right_arm], capabilities: [camera], suitability: 2}
    b6: {duration: 2, effects: ["p2"], collaboration: joint, min_agents: 2, max_agents: 3, suitability: 0.5, failure_rate: 0.6, max_retries: 1}
    b7: {duration: 1}
    w8: {kind: condition, condition: p2}
    b9: {duration: 2, preconditions: ["i0"], effects: ["p3"], resources: [right_arm], suitability: 3}
robots:
  - {id: r1, capabilities: [arm, lift], speed: 2, suitability: {b9: 0.5}}
  - {id: r2, capabilities: [arm, camera], position: [1, 2], speed: 2}
  - {id: r3, capabilities: [arm, camera], position: [6, 1]}
world:
  predicates: {e0: false, e1: false, h1: true, i0: true}
events:
  - {at: 2.5, set: {e0: true}}
  - {at: 4, set: {h1: false}}
  - {at: 5, set: {e1: true}}
clock: {kind: virtual}
seed: 2000846
