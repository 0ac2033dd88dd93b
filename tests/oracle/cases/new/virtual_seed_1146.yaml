# oracle_test virtual seed 1146 (generator seed 1146): behaviors of r1: runtime [b0 b0 b2 b3 b4 m0 m1 ], oracle [b0 b0 b3 b4 m0 m1 ]; behaviors of r2: runtime [b0 b1 b4 b5 ], oracle [b0 b1 b2 b4 b5 ]; rounds: runtime 18, oracle 19; 
# random scenario, seed 1146
scenario: random_1146
task:
  task: random_1146
  tree: "(AND (AND b0 b1 b0) (THEN b0 b2) (WHILE (THEN b3 b4) m0) (WHILE b5 m1))"
  behaviors:
    b0: {duration: 3}
    b1: {duration: 3, preconditions: ["i1"]}
    b2: {duration: 2, effects: ["p0"]}
    b3: {duration: 0.5, effects: ["p1"]}
    b4: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 2}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm]}
    b5: {duration: 0.5, effects: ["p2"], suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 1, capabilities: [lift, arm]}
robots:
  - {id: r1, capabilities: [arm, camera, lift]}
  - {id: r2}
world:
  predicates: {i0: true, i1: true}
events:
  - {at: 1, set: {h1: false}}
clock: {kind: virtual}
seed: 1146
