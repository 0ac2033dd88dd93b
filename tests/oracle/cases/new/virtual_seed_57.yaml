# oracle_test virtual seed 57 (generator seed 57): makespan: runtime 4.5, oracle 5; behaviors of r1: runtime [b0 b1 b1 b2 b2 b4 b7 m1 ], oracle [b0 b1 b2 b2 b4 b7 m1 ]; behaviors of r2: runtime [b0 m0 ], oracle [b0 b1 m0 ]; 
# random scenario, seed 57
scenario: random_57
task:
  task: random_57
  tree: "(WHILE (AND (THEN (WHILE (THEN b0 b1) m0) (OR b2 b3) b4 (OR b2 w5)) (THEN (OR b1 b6) b7)) m1)"
  behaviors:
    b0: {duration: 1.5, preconditions: ["e1"], effects: ["p0"], collaboration: joint, min_agents: 2, max_agents: 2}
    b1: {duration: 1, effects: ["p1"]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm], capabilities: [arm]}
    b2: {duration: 0.5}
    b3: {duration: 1, capabilities: [arm]}
    b4: {duration: 0.5, preconditions: ["i0"], effects: ["p2"], resources: [body, right_arm], suitability: 0.5}
    w5: {kind: condition, condition: i0}
    b6: {duration: 2, preconditions: ["i0"]}
    b7: {duration: 2, preconditions: ["i0"], effects: ["p3"]}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm], position: [4, 5], speed: 2}
  - {id: r2, capabilities: [arm, camera], position: [2, 6]}
  - {id: r3, position: [2, 4], speed: 0.5}
world:
  predicates: {e0: false, e1: false, i0: true}
events:
  - {at: 2.5, set: {e0: true}}
  - {at: 2.5, set: {e1: true}}
clock: {kind: virtual}
seed: 57
