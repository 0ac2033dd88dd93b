# oracle_test dense seed 403 (generator seed 2000403): behaviors of r1: runtime [b11 b3 b5 b7 b8 w6 ], oracle [b11 b3 b5 b7 b8 ]; behaviors of r2: runtime [b3 b4 m0 ], oracle [b3 b4 m0 w6 ]; 
# random scenario, seed 2000403
scenario: random_2000403
task:
  task: random_2000403
  tree: "(AND (OR b0 b1 b2 b3) (WHILE (THEN (THEN b4 b5) w6 b7 b8) m0) (THEN b9 b10) b11)"
  behaviors:
    b0: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera], failure_rate: 0.6, max_retries: 0}
    b1: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 2, failure_rate: 0.2, max_retries: 0}
    b2: {duration: 2, effects: ["p0"], resources: [body, right_arm]}
    b3: {duration: 1.5, preconditions: ["e1"], effects: ["p1"], collaboration: joint, min_agents: 4, max_agents: 5, failure_rate: 0.4, max_retries: 0}
    b4: {duration: 3, preconditions: ["e0"], effects: ["p2"], resources: [right_arm]}
    b5: {duration: 1.5, resources: [left_arm]}
    w6: {kind: condition, condition: p2, resources: [sensor], suitability: 0.5}
    b7: {duration: 2, resources: [left_arm, right_arm], failure_rate: 0.2, max_retries: 0}
    b8: {duration: 2, preconditions: ["e0"], effects: ["p3"], resources: [left_arm, right_arm], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [camera, lift], suitability: 3}
    b9: {duration: 1.5, effects: ["p4"], resources: [right_arm], capabilities: [arm], suitability: 3}
    b10: {duration: 1, effects: ["p5"], resources: [left_arm], failure_rate: 0.4, max_retries: 1}
    b11: {duration: 3, resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 2}
robots:
  - {id: r1, position: [0, 3], speed: 0.5}
  - {id: r2, capabilities: [camera, lift], position: [0, 3]}
  - {id: r3, position: [4, 6], speed: 2}
  - {id: r4, speed: 2}
  - {id: r5, capabilities: [arm, camera], position: [4, 0]}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 2.5, set: {e1: true}}
  - {at: 3, set: {e0: true}}
  - {at: 3, set: {h0: false}}
clock: {kind: virtual}
seed: 2000403
