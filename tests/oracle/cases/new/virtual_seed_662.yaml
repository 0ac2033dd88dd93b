# oracle_test virtual seed 662 (generator seed 662): makespan: runtime 15, oracle 13.5; 
# random scenario, seed 662
scenario: random_662
task:
  task: random_662
  tree: "(AND (THEN b0 b1 w2 b3) (THEN b4 b4 b5 b6) (WHILE (AND b7 b6 w8) b9) (THEN b10 b11))"
  behaviors:
    b0: {duration: 2, preconditions: ["u0"], resources: [left_arm, right_arm], suitability: 2, object: o1}
    b1: {duration: 2, preconditions: ["i0"], resources: [left_arm], object: o0}
    w2: {kind: condition, condition: e1, resources: [sensor], suitability: 3, object: o0}
    b3: {duration: 2, preconditions: ["e1"], effects: ["p1"], capabilities: [camera]}
    b4: {duration: 0.5, effects: ["p2"], resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2, object: o1}
    b5: {duration: 1.5, preconditions: ["i0"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 2, object: o1}
    b6: {duration: 3}
    b7: {duration: 2, preconditions: ["e0"], collaboration: joint, min_agents: 2, max_agents: 2}
    w8: {kind: condition, condition: e1}
    b9: {duration: 2, collaboration: joint, min_agents: 2, max_agents: 2}
    b10: {duration: 2, preconditions: ["e1"], collaboration: joint, min_agents: 2, max_agents: 2}
    b11: {duration: 3, resources: [right_arm], capabilities: [camera]}
robots:
  - {id: r1, capabilities: [arm, lift], position: [6, 0]}
  - {id: r2, capabilities: [camera], position: [4, 0], speed: 0.5}
world:
  predicates: {e0: false, e1: false, i0: true}
  objects: {o0: [0, 3], o1: [2, 3]}
events:
  - {at: 5, set: {e0: true}}
  - {at: 5, set: {e1: true}}
clock: {kind: virtual}
seed: 662
