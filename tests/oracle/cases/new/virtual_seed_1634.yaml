# oracle_test virtual seed 1634 (generator seed 1634): behaviors of r1: runtime [b3 b4 b5 b6 m0 ], oracle [b4 b5 b6 m0 ]; behaviors of r3: runtime [b3 b5 ], oracle [b3 b3 b5 ]; 
# random scenario, seed 1634
scenario: random_1634
task:
  task: random_1634
  tree: "(WHILE (THEN w0 (AND b1 b2) (THEN b3 b4 b3) (THEN b5 b6)) m0)"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: i0, resources: [sensor], capabilities: [lift], suitability: 3}
    b1: {duration: 1, preconditions: ["i0"], effects: ["p0"], resources: [left_arm], suitability: 2}
    b2: {duration: 2, effects: ["p1"]}
    b3: {duration: 1, effects: ["p2"], capabilities: [arm], suitability: 3}
    b4: {duration: 3, collaboration: joint, min_agents: 2, max_agents: 2}
    b5: {duration: 1, effects: ["p3"], collaboration: joint, min_agents: 4, max_agents: 5}
    b6: {duration: 1.5, preconditions: ["p2"], effects: ["p4"]}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [right_arm]}
robots:
  - {id: r1, capabilities: [arm], speed: 2}
  - {id: r2, suitability: {w0: 2}}
  - {id: r3, capabilities: [arm], speed: 2}
  - {id: r4}
  - {id: r5, capabilities: [camera, lift], speed: 2}
  - {id: r6, capabilities: [arm, lift]}
  - {id: r7, capabilities: [arm, camera, lift], speed: 2}
  - {id: r8, capabilities: [camera, lift]}
world:
  predicates: {i0: true}
clock: {kind: virtual}
seed: 1634
