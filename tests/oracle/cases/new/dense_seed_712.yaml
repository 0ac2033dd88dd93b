# oracle_test dense seed 712 (generator seed 2000712): makespan: runtime 4.75, oracle 5.75; behaviors of r1: runtime [b0 b5 b6 b7 b8 ], oracle [b0 b2 b5 b6 b7 b8 ]; behaviors of r3: runtime [b0 b1 b5 b6 b7 ], oracle [b0 b1 b5 b7 ]; behaviors of r4: runtime [b3 b5 b7 ], oracle [b3 b5 b6 b7 ]; behaviors of r5: runtime [b2 b8 ], oracle [b8 ]; rounds: runtime 16, oracle 18; 
# random scenario, seed 2000712
scenario: random_2000712
task:
  task: random_2000712
  tree: "(AND (THEN (THEN b0 b1) b2) (THEN (OR b3 b4) (THEN b5 b6)) (AND b7 b8))"
  goals: {"0.0.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 3, resources: [right_arm], collaboration: joint, min_agents: 3, max_agents: 3, suitability: 2}
    b1: {duration: 1.5, capabilities: [arm]}
    b2: {duration: 0.5, preconditions: ["e0"], resources: [left_arm, right_arm]}
    b3: {duration: 1, resources: [left_arm, right_arm]}
    b4: {duration: 3, effects: ["p0"], collaboration: joint, min_agents: 3, max_agents: 3}
    b5: {duration: 2, effects: ["p1"], resources: [body, left_arm], collaboration: joint, min_agents: 4, max_agents: 4, suitability: 3}
    b6: {duration: 1.5, collaboration: joint, min_agents: 2, max_agents: 2}
    b7: {duration: 3, effects: ["p2"], collaboration: joint, min_agents: 4, max_agents: 4, suitability: 3}
    b8: {duration: 3, resources: [body, left_arm], collaboration: joint, min_agents: 3, max_agents: 3}
robots:
  - {id: r1, speed: 2}
  - {id: r2, suitability: {b6: 0.5}}
  - {id: r3, capabilities: [arm]}
  - {id: r4, capabilities: [lift]}
  - {id: r5, capabilities: [lift]}
world:
  predicates: {e0: false, e1: false}
events:
  - {at: 0.5, set: {e1: true}}
  - {at: 2.5, set: {e0: true}}
clock: {kind: virtual}
seed: 2000712
