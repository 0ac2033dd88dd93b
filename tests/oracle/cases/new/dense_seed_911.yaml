# oracle_test dense seed 911 (generator seed 2000911): behaviors of r2: runtime [b1 b2 b3 b3 w5 w6 ], oracle [b0 b1 b2 b3 b3 w5 ]; behaviors of r3: runtime [b0 b1 b2 b3 b3 ], oracle [b1 b2 b3 b3 ]; behaviors of r4: runtime [b1 b2 b3 b3 ], oracle [b1 b2 b3 b3 w6 ]; rounds: runtime 16, oracle 17; 
# random scenario, seed 2000911
scenario: random_2000911
task:
  task: random_2000911
  tree: "(AND (THEN b0 b1 b2) (THEN b3 b4) (THEN w5 (THEN w6 b3)) (OR (OR b7 b8) (OR b9 w10)))"
  goals: {"0.2": {name: g0, collaboration: joint}, "0.2.1": {name: g1, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, effects: ["p0"]}
    b1: {duration: 0.5, resources: [body, right_arm], collaboration: joint, min_agents: 4, max_agents: 4}
    b2: {duration: 3, effects: ["p1"], resources: [left_arm], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [arm], suitability: 0.5}
    b3: {duration: 0.5, collaboration: joint, min_agents: 4, max_agents: 4, suitability: 3}
    b4: {duration: 1, effects: ["p2"], suitability: 2}
    w5: {kind: condition, condition: i0, suitability: 3}
    w6: {kind: condition, condition: e0, capabilities: [lift]}
    b7: {duration: 2, effects: ["p3"], resources: [body, left_arm]}
    b8: {duration: 1.5, preconditions: ["!z2"], effects: ["p4"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 2}
    b9: {duration: 1.5}
    w10: {kind: condition, condition: i0, resources: [sensor]}
robots:
  - {id: r1, suitability: {w5: 0.5}}
  - {id: r2, capabilities: [arm, lift]}
  - {id: r3, capabilities: [arm], speed: 2}
  - {id: r4, capabilities: [arm, camera, lift], speed: 0.5}
world:
  predicates: {e0: false, i0: true}
events:
  - {at: 2, set: {e0: true}}
clock: {kind: virtual}
seed: 2000911
