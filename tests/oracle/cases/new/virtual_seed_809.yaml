# oracle_test virtual seed 809 (generator seed 809): behaviors of r2: runtime [b0 b4 m1 ], oracle [b4 m1 ]; behaviors of r3: runtime [b3 b8 m0 w2 ], oracle [b0 b3 b8 m0 w2 ]; rounds: runtime 12, oracle 13; 
# random scenario, seed 809
scenario: random_809
task:
  task: random_809
  tree: "(AND (WHILE (OR (AND b0 (AND b1 w2 b3 b4)) (THEN b5 b6)) m0) (AND (OR b7 b8 b9) (WHILE (OR w10 b11) m1) b12))"
  goals: {"0.1": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 0.5, resources: [right_arm], failure_rate: 0.4, max_retries: 2}
    b1: {duration: 1.5, preconditions: ["e0"], resources: [left_arm, right_arm]}
    w2: {kind: condition, condition: e1, resources: [sensor], capabilities: [lift]}
    b3: {duration: 1, collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [lift]}
    b4: {duration: 1, effects: ["p0"]}
    b5: {duration: 1.5, failure_rate: 0.4, max_retries: 0}
    b6: {duration: 1, effects: ["p1"], capabilities: [lift], failure_rate: 0.2, max_retries: 0}
    m0: {kind: maintain, condition: h0, duration: 1.5, resources: [left_arm]}
    b7: {duration: 1}
    b8: {duration: 1.5, effects: ["p2"], capabilities: [lift], suitability: 2}
    b9: {duration: 1.5, effects: ["p3"], collaboration: joint, min_agents: 4, max_agents: 4}
    w10: {kind: condition, condition: e1}
    b11: {duration: 3, capabilities: [lift]}
    m1: {kind: maintain, condition: h1, duration: 0.5, resources: [left_arm]}
    b12: {duration: 3, failure_rate: 0.2, max_retries: 0}
robots:
  - {id: r1, capabilities: [camera]}
  - {id: r2}
  - {id: r3, capabilities: [camera, lift], speed: 0.5}
  - {id: r4, capabilities: [lift]}
world:
  predicates: {e0: false, e1: false, h0: true}
events:
  - {at: 1, set: {e0: true}}
  - {at: 3, set: {e1: true}}
  - {at: 8, set: {h0: false}}
clock: {kind: virtual}
seed: 809
