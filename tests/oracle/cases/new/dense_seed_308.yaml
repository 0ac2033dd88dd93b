# oracle_test dense seed 308 (generator seed 2000308): makespan: runtime 17.25, oracle 14.25; behaviors of r1: runtime [b0 b4 b5 b6 b7 m1 w9 ], oracle [b0 b4 b5 b7 m1 w9 ]; behaviors of r6: runtime [m0 ], oracle [b6 m0 ]; 
# random scenario, seed 2000308
scenario: random_2000308
task:
  task: random_2000308
  tree: "(AND b0 (WHILE (THEN (AND b1 b2) b3 (THEN b4 b5 b6 b7)) m0) (WHILE (OR w8 (OR w9 b10) b11) m1))"
  goals: {"0.2": {name: g0, collaboration: exclusive}, "0.2.0": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, effects: ["p0"], resources: [body, right_arm], failure_rate: 0.6, max_retries: 1}
    b1: {duration: 2, resources: [body, left_arm], capabilities: [camera], suitability: 0.5, object: o2, failure_rate: 0.6, max_retries: 0}
    b2: {duration: 1.5, resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 4, failure_rate: 0.6, max_retries: 0}
    b3: {duration: 3, resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 3, suitability: 0.5}
    b4: {duration: 1.5, resources: [body, left_arm], collaboration: joint, min_agents: 3, max_agents: 4, object: o0}
    b5: {duration: 3, collaboration: joint, min_agents: 4, max_agents: 4, capabilities: [camera], failure_rate: 0.4, max_retries: 1}
    b6: {duration: 2, resources: [left_arm]}
    b7: {duration: 2, resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 4, suitability: 2, failure_rate: 0.2, max_retries: 2}
    m0: {kind: maintain, condition: h0, duration: 0.5, capabilities: [arm]}
    w8: {kind: condition, condition: i0, resources: [sensor], suitability: 3, object: o1}
    w9: {kind: condition, condition: i0, resources: [sensor]}
    b10: {duration: 2, effects: ["p1"], resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5, failure_rate: 0.4, max_retries: 1}
    b11: {duration: 1, resources: [right_arm], suitability: 2}
    m1: {kind: maintain, condition: h1, duration: 2, resources: [left_arm], object: o1}
robots:
  - {id: r1, capabilities: [camera, lift], position: [4, 6], speed: 0.5}
  - {id: r2, capabilities: [camera, lift], position: [2, 4]}
  - {id: r3, position: [1, 0]}
  - {id: r4, capabilities: [camera, lift], position: [1, 5]}
  - {id: r5, capabilities: [camera], position: [5, 1]}
  - {id: r6, capabilities: [arm], position: [6, 5], speed: 2}
world:
  predicates: {h0: true, i0: true}
  objects: {o0: [6, 6], o1: [3, 0], o2: [2, 1]}
events:
  - {at: 8, set: {h0: false}}
clock: {kind: virtual}
seed: 2000308
