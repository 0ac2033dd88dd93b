# oracle_test virtual seed 1205 (generator seed 1205): makespan: runtime 28.75, oracle 31; behaviors of r1: runtime [b0 b3 b4 b7 b8 m0 m2 m3 ], oracle [b0 b3 b4 b6 b7 b8 m0 m2 m3 ]; behaviors of r3: runtime [b1 b6 ], oracle [b1 ]; 
# random scenario, seed 1205
scenario: random_1205
task:
  task: random_1205
  tree: "(WHILE (WHILE (THEN (THEN b0 (OR b1 b2) b3) (WHILE (THEN b4 b5 b6) m0) (THEN b5 (WHILE (WHILE b7 m1) m2) (OR b8 b9))) m3) m4)"
  goals: {"0.0.0.1.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2, effects: ["p0"]}
    b1: {duration: 2, capabilities: [lift]}
    b2: {duration: 3, preconditions: ["i1"], effects: ["p1"], resources: [left_arm, right_arm], capabilities: [arm]}
    b3: {duration: 1.5}
    b4: {duration: 1, effects: ["p2"], capabilities: [arm]}
    b5: {duration: 2, resources: [body, left_arm]}
    b6: {duration: 1.5}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [right_arm]}
    b7: {duration: 3, effects: ["p3"], suitability: 2}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm]}
    m2: {kind: maintain, condition: h2, duration: 0.5, resources: [right_arm]}
    b8: {duration: 1, effects: ["p4"], collaboration: joint, min_agents: 2, max_agents: 2}
    b9: {duration: 1, effects: ["p5"], capabilities: [arm]}
    m3: {kind: maintain, condition: h3, duration: 0.5, resources: [left_arm]}
    m4: {kind: maintain, condition: h4, duration: 2, resources: [right_arm]}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 0.5, suitability: {m4: 0.5}}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [arm, camera, lift], speed: 2}
world:
  predicates: {e0: false, h3: true, i0: true, i1: true}
events:
  - {at: 1, set: {h0: false}}
  - {at: 1, set: {h4: false}}
  - {at: 2, set: {e0: true}}
  - {at: 8, set: {h1: false}}
  - {at: 8, set: {h3: false}}
clock: {kind: virtual}
seed: 1205
