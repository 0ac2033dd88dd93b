# oracle_test dense seed 78 (generator seed 2000078): behaviors of r1: runtime [b1 m0 w0 w2 w4 w7 ], oracle [b1 m0 w0 w2 w7 ]; behaviors of r2: runtime [b1 b5 b5 b8 ], oracle [b1 b5 b5 b8 w4 ]; 
# random scenario, seed 2000078
scenario: random_2000078
task:
  task: random_2000078
  tree: "(WHILE (AND w0 (THEN (AND b1 w2 b3) w4 (THEN b5 b5 w6 w7) b8)) m0)"
  behaviors:
    w0: {kind: condition, condition: e1, resources: [sensor]}
    b1: {duration: 3, preconditions: ["e0"], effects: ["p0"], resources: [right_arm], collaboration: joint, min_agents: 3, max_agents: 4, suitability: 3}
    w2: {kind: condition, condition: e0}
    b3: {duration: 0.5, preconditions: ["e1"], effects: ["p1"], resources: [left_arm, right_arm], suitability: 0.5}
    w4: {kind: condition, condition: p1, capabilities: [arm], suitability: 2}
    b5: {duration: 2, resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 3, suitability: 0.5}
    w6: {kind: condition, condition: e0, resources: [sensor], capabilities: [camera, arm], suitability: 2}
    w7: {kind: condition, condition: p1, resources: [sensor], suitability: 2}
    b8: {duration: 0.5, resources: [left_arm, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, failure_rate: 0.6, max_retries: 1}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm], capabilities: [arm], suitability: 2}
robots:
  - {id: r1, capabilities: [arm], speed: 0.5}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [camera, lift], speed: 0.5}
  - {id: r4, capabilities: [arm, camera]}
  - {id: r5, capabilities: [lift], speed: 0.5}
  - {id: r6, capabilities: [camera, lift], speed: 0.5}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 2.5, set: {e0: true}}
  - {at: 3, set: {h0: false}}
clock: {kind: virtual}
seed: 2000078
