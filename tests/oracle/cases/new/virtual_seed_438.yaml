# oracle_test virtual seed 438 (generator seed 438): makespan: runtime 4, oracle 5; rounds: runtime 9, oracle 10; 
# random scenario, seed 438
scenario: random_438
task:
  task: random_438
  tree: "(AND (AND (OR b0 b1 b2) (THEN b3 b4)) (OR b5 b3 (WHILE w6 m0) b7))"
  behaviors:
    b0: {duration: 1.5, preconditions: ["u0"], collaboration: joint, min_agents: 2, max_agents: 2}
    b1: {duration: 1.5, suitability: 3}
    b2: {duration: 1, resources: [left_arm], suitability: 0.5}
    b3: {duration: 1.5, resources: [body, right_arm], capabilities: [lift]}
    b4: {duration: 1, effects: ["p1"], collaboration: joint, min_agents: 2, max_agents: 2}
    b5: {duration: 1, preconditions: ["e1"], effects: ["p2"], suitability: 2}
    w6: {kind: condition, condition: e0, capabilities: [lift]}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [left_arm]}
    b7: {duration: 1, effects: ["p3"]}
robots:
  - {id: r1, capabilities: [lift]}
  - {id: r2, capabilities: [camera]}
world:
  predicates: {e0: false, e1: false, i0: true, i1: true}
events:
  - {at: 2.5, set: {e0: true}}
  - {at: 3, set: {e1: true}}
  - {at: 8, set: {h0: false}}
clock: {kind: virtual}
seed: 438
