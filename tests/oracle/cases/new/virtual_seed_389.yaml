# oracle_test virtual seed 389 (generator seed 389): behaviors of r1: runtime [b0 b1 b1 b3 b4 b6 ], oracle [b0 b1 b1 b3 b6 ]; behaviors of r2: runtime [b1 b1 b2 b7 ], oracle [b1 b1 b2 b4 b7 ]; rounds: runtime 16, oracle 18; 
# random scenario, seed 389
scenario: random_389
task:
  task: random_389
  tree: "(AND (THEN (AND b0 b1) b1 b2 (AND b3 b4)) (OR b1 (WHILE (WHILE b5 m0) m1)) (OR (AND b6 b7) (WHILE b8 m2)) (OR b1 b0))"
  goals: {"0.0.0": {name: g0, collaboration: exclusive}, "0.1.1": {name: g1, collaboration: exclusive}, "0.1.1.0": {name: g2, collaboration: exclusive}}
  behaviors:
    b0: {duration: 2, effects: ["p0"]}
    b1: {duration: 2}
    b2: {duration: 2, effects: ["p1"], resources: [body, left_arm], capabilities: [lift]}
    b3: {duration: 3, effects: ["p2"], resources: [body, left_arm]}
    b4: {duration: 3, preconditions: ["i0"], resources: [right_arm], suitability: 3, object: o0}
    b5: {duration: 2, resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm], suitability: 2}
    m1: {kind: maintain, condition: h1, duration: 1, resources: [left_arm], suitability: 0.5, object: o0}
    b6: {duration: 1, resources: [left_arm]}
    b7: {duration: 0.5, effects: ["p3", "!h0"]}
    b8: {duration: 1.5, preconditions: ["!z2"], effects: ["!h0"], resources: [right_arm]}
    m2: {kind: maintain, condition: h2, duration: 2}
robots:
  - {id: r1, position: [1, 0]}
  - {id: r2, capabilities: [arm, lift], position: [5, 2]}
world:
  predicates: {e0: false, i0: true}
  objects: {o0: [5, 4]}
events:
  - {at: 0.5, set: {h0: true}}
  - {at: 1, set: {h2: false}}
  - {at: 4, set: {e0: true}}
  - {at: 6, set: {h1: false}}
clock: {kind: virtual}
seed: 389
