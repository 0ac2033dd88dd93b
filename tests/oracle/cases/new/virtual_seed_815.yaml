# oracle_test virtual seed 815 (generator seed 815): makespan: runtime 13, oracle 12; behaviors of r1: runtime [b0 b1 b2 b8 m0 ], oracle [b0 b2 b8 m0 ]; behaviors of r2: runtime [b0 ], oracle [b0 b1 ]; 
# random scenario, seed 815
scenario: random_815
task:
  task: random_815
  tree: "(AND (THEN b0 b1 b2) (AND b0 b3 b4 b5) (AND b6 b7) (WHILE (OR b8 b9) m0))"
  goals: {"0.1": {name: g0, collaboration: joint}, "0.3": {name: g1, collaboration: exclusive}}
  behaviors:
    b0: {duration: 3, suitability: 2}
    b1: {duration: 2}
    b2: {duration: 1, preconditions: ["i0"], resources: [right_arm]}
    b3: {duration: 2, effects: ["p0"], capabilities: [lift]}
    b4: {duration: 3, preconditions: ["i0"], effects: ["p1"]}
    b5: {duration: 0.5, preconditions: ["i0", "!z0"], effects: ["p2"], collaboration: joint, min_agents: 2, max_agents: 3}
    b6: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm]}
    b7: {duration: 0.5, effects: ["p3"]}
    b8: {duration: 1.5}
    b9: {duration: 3, effects: ["p4"], resources: [left_arm]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [lift]}
robots:
  - {id: r1, capabilities: [arm, lift], speed: 0.5}
  - {id: r2, capabilities: [camera], speed: 0.5}
  - {id: r3, speed: 0.5}
  - {id: r4, capabilities: [arm, camera], speed: 2}
  - {id: r5, capabilities: [arm, camera, lift]}
  - {id: r6, capabilities: [arm]}
  - {id: r7, capabilities: [camera, lift], speed: 2}
  - {id: r8, capabilities: [arm, lift], speed: 0.5}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 815
