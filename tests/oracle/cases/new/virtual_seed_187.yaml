# oracle_test virtual seed 187 (generator seed 187): behaviors of r1: runtime [b0 b2 b3 b5 b6 b7 b8 b8 b9 m1 ], oracle [b0 b2 b3 b5 b6 b7 b8 b9 m1 ]; behaviors of r3: runtime [b2 b3 b5 m0 ], oracle [b2 b3 b5 b8 m0 ]; 
# random scenario, seed 187
scenario: random_187
task:
  task: random_187
  tree: "(WHILE (AND b0 (AND b1 b2 b3 b4) (THEN b5 b6) (THEN (THEN b7 b8) (WHILE (THEN b9 b8) m0))) m1)"
  behaviors:
    b0: {duration: 1}
    b1: {duration: 2, preconditions: ["i1"], capabilities: [lift]}
    b2: {duration: 1.5, preconditions: ["i0"], effects: ["p0"], resources: [right_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    b3: {duration: 2, collaboration: joint, min_agents: 4, max_agents: 4, suitability: 0.5}
    b4: {duration: 2, preconditions: ["e0"], resources: [body, right_arm], suitability: 0.5}
    b5: {duration: 1.5, effects: ["p1"], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [camera]}
    b6: {duration: 2, preconditions: ["p1"], effects: ["p2"], suitability: 0.5}
    b7: {duration: 1, resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera], suitability: 3}
    b8: {duration: 3, effects: ["p3"], resources: [right_arm], capabilities: [camera]}
    b9: {duration: 0.5}
    m0: {kind: maintain, condition: h0, duration: 3}
    m1: {kind: maintain, condition: h1, duration: 3, resources: [left_arm], suitability: 3}
robots:
  - {id: r1, capabilities: [camera]}
  - {id: r2, capabilities: [camera]}
  - {id: r3, capabilities: [camera], suitability: {m0: 2}}
  - {id: r4, capabilities: [lift]}
world:
  predicates: {e0: false, h1: true, i0: true, i1: true}
events:
  - {at: 0.5, set: {e0: true}}
clock: {kind: virtual}
seed: 187
