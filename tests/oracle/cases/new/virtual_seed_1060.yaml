# oracle_test virtual seed 1060 (generator seed 1060): behaviors of r1: runtime [b10 b4 b5 b6 b9 w8 ], oracle [b1 b10 b4 b5 b9 w8 ]; behaviors of r2: runtime [b1 b10 b4 b7 b9 ], oracle [b10 b4 b6 b7 b9 ]; rounds: runtime 15, oracle 17; 
# random scenario, seed 1060
scenario: random_1060
task:
  task: random_1060
  tree: "(AND (AND b0 b1) (OR b2 b3 b4) (THEN b5 b6) (AND b7 w8 b9 b10))"
  behaviors:
    b0: {duration: 1.5, preconditions: ["e0", "u0"], capabilities: [arm]}
    b1: {duration: 1.5, capabilities: [arm]}
    b2: {duration: 2, suitability: 2}
    b3: {duration: 1.5, preconditions: ["!z1"]}
    b4: {duration: 0.5, preconditions: ["e0"], effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2}
    b5: {duration: 1.5, capabilities: [lift]}
    b6: {duration: 1.5, preconditions: ["e0"]}
    b7: {duration: 3}
    w8: {kind: condition, condition: e0, resources: [sensor], capabilities: [arm]}
    b9: {duration: 1.5, effects: ["p2"], collaboration: joint, min_agents: 2, max_agents: 2}
    b10: {duration: 3, preconditions: ["e0"], effects: ["p3"], resources: [left_arm, right_arm], collaboration: joint, min_agents: 2, max_agents: 2}
robots:
  - {id: r1, capabilities: [arm, lift]}
  - {id: r2, capabilities: [arm, camera]}
world:
  predicates: {e0: false}
events:
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 1060
