# oracle_test virtual seed 918 (generator seed 918): makespan: runtime 8.75, oracle 11; 
# random scenario, seed 918
scenario: random_918
task:
  task: random_918
  tree: "(AND (OR b0 b1 (WHILE b2 m0)) (AND b3 b4 b4 b1) (THEN (AND b5 b6 b7 b8) b9) b10)"
  behaviors:
    b0: {duration: 3, resources: [left_arm]}
    b1: {duration: 2, effects: ["p0"]}
    b2: {duration: 3, preconditions: ["u1"], effects: ["p2"], resources: [body, left_arm], suitability: 3}
    m0: {kind: maintain, condition: h0, duration: 0.5, resources: [right_arm], capabilities: [camera, lift]}
    b3: {duration: 0.5, resources: [left_arm], capabilities: [camera]}
    b4: {duration: 3, capabilities: [arm]}
    b5: {duration: 0.5, capabilities: [arm]}
    b6: {duration: 1.5, effects: ["p3"], collaboration: joint, min_agents: 2, max_agents: 2}
    b7: {duration: 1.5, resources: [body, right_arm], capabilities: [arm], suitability: 3}
    b8: {duration: 3, capabilities: [camera, lift]}
    b9: {duration: 2, effects: ["p4", "!h0"], resources: [left_arm, right_arm]}
    b10: {duration: 3, effects: ["p5"], resources: [left_arm], capabilities: [arm]}
robots:
  - {id: r1, capabilities: [camera, lift], speed: 2}
  - {id: r2, capabilities: [arm]}
clock: {kind: virtual}
seed: 918
