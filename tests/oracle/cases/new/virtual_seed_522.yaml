# oracle_test virtual seed 522 (generator seed 522): behaviors of r1: runtime [b10 b11 b12 b4 b7 b8 w1 w5 ], oracle [b10 b11 b12 b7 b8 w1 ]; behaviors of r2: runtime [b3 b4 b6 b7 ], oracle [b3 b4 b6 b7 w5 ]; behaviors of r4: runtime [b0 b3 ], oracle [b0 b3 b4 ]; rounds: runtime 20, oracle 21; 
# random scenario, seed 522
scenario: random_522
task:
  task: random_522
  tree: "(AND (THEN (THEN b0 w1 w2) (THEN b3 b4) w5) (THEN (THEN b6 b7) (OR b8 b9) b10 (THEN b11 b12)))"
  behaviors:
    b0: {duration: 3, capabilities: [arm]}
    w1: {kind: condition, condition: i0, resources: [sensor]}
    w2: {kind: condition, condition: e0, capabilities: [camera]}
    b3: {duration: 1.5, collaboration: joint, min_agents: 3, max_agents: 3}
    b4: {duration: 0.5, effects: ["p0"], collaboration: joint, min_agents: 3, max_agents: 3}
    w5: {kind: condition, condition: i0, resources: [sensor]}
    b6: {duration: 0.5, capabilities: [arm]}
    b7: {duration: 1.5, effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 0.5}
    b8: {duration: 1}
    b9: {duration: 2, effects: ["p2"]}
    b10: {duration: 2, capabilities: [lift]}
    b11: {duration: 3, effects: ["p3"], resources: [left_arm]}
    b12: {duration: 0.5, effects: ["p4"], suitability: 0.5}
robots:
  - {id: r1, capabilities: [camera, lift]}
  - {id: r2, capabilities: [arm]}
  - {id: r3, capabilities: [lift], speed: 0.5}
  - {id: r4, capabilities: [arm]}
  - {id: r5, capabilities: [arm, camera]}
  - {id: r6, capabilities: [camera, lift], speed: 0.5}
world:
  predicates: {e0: false, i0: true}
events:
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 522
