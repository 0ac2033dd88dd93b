# oracle_test virtual seed 53 (generator seed 53): makespan: runtime 4.75, oracle 6; behaviors of r1: runtime [b2 b3 b4 b5 ], oracle [b0 b2 b3 b4 b5 ]; behaviors of r2: runtime [b0 b2 b3 b6 b7 m0 ], oracle [b2 b3 b6 b7 m0 ]; 
# random scenario, seed 53
scenario: random_53
task:
  task: random_53
  tree:
    - "(AND (AND b0 b1) (THEN b2 b3 b4) (AND b5 b6))"
    - "(WHILE b7 m0)"
  behaviors:
    b0: {duration: 3}
    b1: {duration: 3, preconditions: ["i0", "u0"], resources: [left_arm, right_arm]}
    b2: {duration: 0.5, preconditions: ["i1"], effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2}
    b3: {duration: 1.5, effects: ["p2"], resources: [body, left_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b4: {duration: 1.5, preconditions: ["p2"], resources: [body, left_arm], capabilities: [camera], suitability: 2}
    b5: {duration: 0.5, resources: [body, left_arm], suitability: 3}
    b6: {duration: 0.5, preconditions: ["!z0"], capabilities: [camera], suitability: 0.5}
    b7: {duration: 0.5}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [camera], position: [3, 0]}
  - {id: r2, capabilities: [camera, lift], position: [4, 1], speed: 2}
world:
  predicates: {i0: true, i1: true}
clock: {kind: virtual}
seed: 53
