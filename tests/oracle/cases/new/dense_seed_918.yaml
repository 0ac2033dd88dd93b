# oracle_test dense seed 918 (generator seed 2000918): behaviors of r6: runtime [b2 b6 ], oracle [b6 b7 ]; behaviors of r8: runtime [b7 ], oracle [b2 ]; 
# random scenario, seed 2000918
scenario: random_2000918
task:
  task: random_2000918
  tree:
    - "(THEN b0 w1 b2 (OR w3 b4 b5))"
    - "(THEN b6 b7)"
  goals: {"1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5}
    w1: {kind: condition, condition: i0, resources: [sensor]}
    b2: {duration: 1, effects: ["p0"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera], suitability: 3}
    w3: {kind: condition, condition: i0, suitability: 3}
    b4: {duration: 0.5, preconditions: ["i1"], resources: [body, right_arm]}
    b5: {duration: 3, preconditions: ["!z2"], effects: ["p1"], resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 3}
    b6: {duration: 0.5, effects: ["p2"], resources: [body, right_arm], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [arm], suitability: 0.5}
    b7: {duration: 2, resources: [right_arm], collaboration: joint, min_agents: 4, max_agents: 4, capabilities: [camera]}
robots:
  - {id: r1, capabilities: [camera], speed: 2}
  - {id: r2, capabilities: [camera, lift]}
  - {id: r3, capabilities: [arm, lift], suitability: {b4: 2}}
  - {id: r4, capabilities: [camera, lift], speed: 2}
  - {id: r5, capabilities: [arm], speed: 2}
  - {id: r6, capabilities: [arm, camera, lift], speed: 2}
  - {id: r7}
  - {id: r8, capabilities: [camera, lift]}
world:
  predicates: {e0: false, e1: false, i0: true, i1: true}
events:
  - {at: 1, set: {e0: true}}
  - {at: 3, set: {e1: true}}
clock: {kind: virtual}
seed: 2000918
