# oracle_test dense seed 570 (generator seed 2000570): makespan: runtime 14.75, oracle 14.25; behaviors of r1: runtime [b5 m4 w1 ], oracle [b3 b5 m4 w1 ]; behaviors of r2: runtime [b3 b5 b7 b8 m1 m2 m3 ], oracle [b5 b7 b8 m1 m2 m3 ]; rounds: runtime 25, oracle 24; 
# random scenario, seed 2000570
scenario: random_2000570
task:
  task: random_2000570
  tree: "(THEN (THEN (WHILE (OR w0 w1 (WHILE w2 m0)) m1) (AND (WHILE b3 m2) b4)) (THEN (OR b5 b6) (WHILE b7 m3) (WHILE b8 m4)))"
  goals: {"0": {name: g0, collaboration: joint}, "0.0.0": {name: g1, collaboration: joint}, "0.1.1": {name: g2, collaboration: exclusive}}
  behaviors:
    w0: {kind: condition, condition: e1, suitability: 2, object: o0}
    w1: {kind: condition, condition: e1, resources: [sensor], suitability: 2}
    w2: {kind: condition, condition: e0, resources: [sensor], capabilities: [lift], suitability: 3, object: o0}
    m0: {kind: maintain, condition: h0, duration: 1, capabilities: [lift]}
    m1: {kind: maintain, condition: h1, duration: 1.5, object: o0}
    b3: {duration: 0.5, preconditions: ["e1"], effects: ["p0"], resources: [left_arm], failure_rate: 0.4, max_retries: 2}
    m2: {kind: maintain, condition: h2, duration: 2, object: o0}
    b4: {duration: 1, capabilities: [lift], suitability: 3, object: o0}
    b5: {duration: 0.5, resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 5, failure_rate: 0.4, max_retries: 0}
    b6: {duration: 1, effects: ["p1"], resources: [left_arm], collaboration: joint, min_agents: 3, max_agents: 3, failure_rate: 0.4, max_retries: 0}
    b7: {duration: 1.5, effects: ["p2", "!h0"], suitability: 3, object: o0, failure_rate: 0.6, max_retries: 2}
    m3: {kind: maintain, condition: h3, duration: 3, resources: [left_arm], suitability: 3, object: o0}
    b8: {duration: 3, effects: ["!h2"], resources: [body, left_arm], suitability: 2, object: o0, failure_rate: 0.6, max_retries: 0}
    m4: {kind: maintain, condition: h4, duration: 1, resources: [right_arm], suitability: 0.5}
robots:
  - {id: r1, capabilities: [lift], position: [6, 3]}
  - {id: r2, position: [2, 5]}
  - {id: r3, capabilities: [arm, lift], position: [3, 4]}
  - {id: r4, position: [6, 1], speed: 2}
  - {id: r5, capabilities: [arm, camera, lift], position: [2, 3], speed: 2}
world:
  predicates: {e0: false, e1: false, h3: true}
  objects: {o0: [0, 5]}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 1, set: {e0: true}}
  - {at: 4, set: {h3: false}}
clock: {kind: virtual}
seed: 2000570
