# oracle_test virtual seed 1015 (generator seed 1015): makespan: runtime 6, oracle 5.5; behaviors of r1: runtime [b4 b7 w9 ], oracle [b4 w0 w9 ]; behaviors of r2: runtime [m0 w0 ], oracle [b7 m0 ]; rounds: runtime 12, oracle 11; 
# random scenario, seed 1015
scenario: random_1015
task:
  task: random_1015
  tree:
    - "(OR w0 b1 w2 b3)"
    - "(AND (AND b4 b5 w6 b7) (WHILE (OR b8 w9 b10) m0))"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: e1}
    b1: {duration: 2, preconditions: ["e1", "!z0"], collaboration: joint, min_agents: 3, max_agents: 3, failure_rate: 0.2, max_retries: 0}
    w2: {kind: condition, condition: i0, capabilities: [camera]}
    b3: {duration: 2}
    b4: {duration: 2, effects: ["p0"]}
    b5: {duration: 1.5, capabilities: [camera]}
    w6: {kind: condition, condition: e0}
    b7: {duration: 1, preconditions: ["i0"], capabilities: [arm]}
    b8: {duration: 2}
    w9: {kind: condition, condition: e0, capabilities: [camera], suitability: 2}
    b10: {duration: 2, preconditions: ["e0", "!z2"]}
    m0: {kind: maintain, condition: h0, duration: 1.5}
robots:
  - {id: r1, capabilities: [arm, camera, lift]}
  - {id: r2, capabilities: [arm], speed: 2}
  - {id: r3, capabilities: [camera], speed: 0.5}
world:
  predicates: {e0: false, e1: false, i0: true}
events:
  - {at: 4.5, set: {h0: true}}
  - {at: 5, set: {e0: true}}
  - {at: 5, set: {e1: true}}
clock: {kind: virtual}
seed: 1015
