# oracle_test dense seed 867 (generator seed 2000867): behaviors of r1: runtime [b3 b4 ], oracle [b3 ]; behaviors of r2: runtime [b2 m0 ], oracle [b2 b4 m0 ]; 
# random scenario, seed 2000867
scenario: random_2000867
task:
  task: random_2000867
  tree: "(OR (AND (OR b0 b1 b2) (WHILE (THEN b3 b4) m0)) (THEN b5 (OR b6 w7 w8 b2)))"
  behaviors:
    b0: {duration: 3, resources: [left_arm, right_arm]}
    b1: {duration: 2, preconditions: ["u0"], resources: [body, left_arm], capabilities: [arm], suitability: 3}
    b2: {duration: 3}
    b3: {duration: 0.5, resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b4: {duration: 0.5, resources: [left_arm], suitability: 0.5}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [right_arm], capabilities: [arm], suitability: 2}
    b5: {duration: 3, preconditions: ["i1"], effects: ["p1"], collaboration: joint, min_agents: 3, max_agents: 3}
    b6: {duration: 1, preconditions: ["p1"], capabilities: [arm]}
    w7: {kind: condition, condition: p1, capabilities: [arm]}
    w8: {kind: condition, condition: e0, suitability: 3}
robots:
  - {id: r1, speed: 2}
  - {id: r2, capabilities: [arm, camera], speed: 0.5}
  - {id: r3, capabilities: [arm, camera, lift], speed: 0.5}
world:
  predicates: {e0: false, e1: false, h0: true, i0: true, i1: true}
events:
  - {at: 2.5, set: {e0: true}}
  - {at: 5, set: {e1: true}}
  - {at: 8, set: {h0: false}}
clock: {kind: virtual}
seed: 2000867
