# oracle_test virtual seed 112 (generator seed 112): makespan: runtime 3.75, oracle 2.75; behaviors of r1: runtime [b2 b4 b5 m0 w0 ], oracle [b2 b4 m0 w0 ]; behaviors of r2: runtime [b1 b2 b3 b4 ], oracle [b1 b2 b3 b4 b5 ]; 
# random scenario, seed 112
scenario: random_112
task:
  task: random_112
  tree: "(AND (THEN w0 b1 b2) (WHILE (THEN (THEN b3 b4) b5) m0))"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: i0, resources: [sensor], capabilities: [lift]}
    b1: {duration: 1.5, resources: [body, left_arm]}
    b2: {duration: 0.5, resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2}
    b3: {duration: 0.5, preconditions: ["i0"], resources: [left_arm], capabilities: [arm]}
    b4: {duration: 1.5, collaboration: joint, min_agents: 2, max_agents: 2}
    b5: {duration: 2, effects: ["p0"], capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm]}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [arm, camera, lift], speed: 2}
world:
  predicates: {e0: false, e1: false, i0: true}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 5, set: {e0: true}}
clock: {kind: virtual}
seed: 112
