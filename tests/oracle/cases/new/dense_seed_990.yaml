# oracle_test dense seed 990 (generator seed 2000990): makespan: runtime 6.5, oracle 8; behaviors of r1: runtime [b1 m0 ], oracle [m0 ]; behaviors of r2: runtime [b2 ], oracle [b1 b2 ]; rounds: runtime 9, oracle 13; 
# random scenario, seed 2000990
scenario: random_2000990
task:
  task: random_2000990
  tree: "(WHILE (WHILE (OR w0 b1) b2) m0)"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    w0: {kind: condition, condition: i1, object: o0}
    b1: {duration: 1.5, preconditions: ["!z0"], resources: [left_arm], capabilities: [lift], suitability: 3, failure_rate: 0.2, max_retries: 2}
    b2: {duration: 1.5, resources: [left_arm], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5, object: o0, failure_rate: 0.6, max_retries: 0}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [right_arm]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [1, 1], speed: 0.5}
  - {id: r2, capabilities: [arm, lift], position: [5, 0]}
  - {id: r3, capabilities: [lift], position: [5, 2]}
  - {id: r4, position: [4, 2], speed: 2}
  - {id: r5, capabilities: [lift], position: [5, 3]}
world:
  predicates: {e0: false, i0: true, i1: true}
  objects: {o0: [5, 0]}
events:
  - {at: 2, set: {h0: false}}
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 2000990
