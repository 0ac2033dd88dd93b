# oracle_test virtual seed 529 (generator seed 529): behaviors of r1: runtime [b5 b8 ], oracle [b1 b5 b6 b7 ]; behaviors of r2: runtime [b0 b1 b6 b7 ], oracle [b0 b8 ]; 
# random scenario, seed 529
scenario: random_529
task:
  task: random_529
  tree: "(AND (AND (THEN b0 b1 b2 (AND b3 b4)) b5) (WHILE (THEN (AND b6 b7 b8 b9) (OR b10 b11 b12)) m0))"
  behaviors:
    b0: {duration: 0.5, resources: [body, right_arm], suitability: 0.5}
    b1: {duration: 1, effects: ["p0"], capabilities: [camera]}
    b2: {duration: 2, resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [camera], suitability: 0.5}
    b3: {duration: 1, preconditions: ["i0"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 3}
    b4: {duration: 1, effects: ["p1"]}
    b5: {duration: 0.5, effects: ["p2"], suitability: 3}
    b6: {duration: 3, effects: ["p3"], suitability: 0.5}
    b7: {duration: 0.5, preconditions: ["!z0"], effects: ["p4"]}
    b8: {duration: 2, effects: ["p5"], suitability: 3}
    b9: {duration: 2, preconditions: ["u6"]}
    b10: {duration: 1.5}
    b11: {duration: 2, effects: ["p7"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5}
    b12: {duration: 0.5, preconditions: ["p3", "!z1"], effects: ["p8"]}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [camera], speed: 2}
  - {id: r2, capabilities: [camera, lift], speed: 2}
world:
  predicates: {i0: true, i1: true}
clock: {kind: virtual}
seed: 529
