# oracle_test dense seed 883 (generator seed 2000883): makespan: runtime 7.5, oracle 10.5; behaviors of r1: runtime [b4 m0 w1 ], oracle [b2 b4 m0 w1 ]; behaviors of r2: runtime [b0 b2 b3 b4 ], oracle [b0 b3 b4 ]; 
# random scenario, seed 2000883
scenario: random_2000883
task:
  task: random_2000883
  tree: "(WHILE (THEN b0 (THEN w1 b2 b3) (OR b4 b5 (THEN b6 w7))) m0)"
  goals: {"0.0.1": {name: g0, collaboration: joint}, "0.0.2.2": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, effects: ["p0"], resources: [left_arm, right_arm]}
    w1: {kind: condition, condition: e0, resources: [sensor]}
    b2: {duration: 3, preconditions: ["e0"], resources: [body, right_arm], suitability: 2}
    b3: {duration: 0.5, resources: [left_arm, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5}
    b4: {duration: 0.5, collaboration: joint, min_agents: 4, max_agents: 4}
    b5: {duration: 3, preconditions: ["e0"], effects: ["p1"], resources: [right_arm]}
    b6: {duration: 1.5, effects: ["p2"], resources: [body, right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm]}
    w7: {kind: condition, condition: e0}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 0.5}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [arm], speed: 2}
  - {id: r4, capabilities: [arm, lift]}
  - {id: r5, capabilities: [camera]}
  - {id: r6}
  - {id: r7, capabilities: [arm, camera, lift], speed: 2}
  - {id: r8, capabilities: [arm, camera, lift]}
world:
  predicates: {e0: false, e1: false, i0: true}
events:
  - {at: 3, set: {e0: true}}
  - {at: 4, set: {e1: true}}
clock: {kind: virtual}
seed: 2000883
