# oracle_test virtual seed 829 (generator seed 829): makespan: runtime 11.25, oracle 9.75; behaviors of r1: runtime [b0 b11 b12 b2 ], oracle [b0 b1 b11 b2 ]; behaviors of r3: runtime [b1 b11 ], oracle [b11 b12 ]; 
# random scenario, seed 829
scenario: random_829
task:
  task: random_829
  tree: "(WHILE (AND (THEN b0 b1 b2 b3) (OR b4 (AND b5 b6 b7) b8) (AND b9 (AND b10 b11 b12))) m0)"
  goals: {"0.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 1.5, resources: [left_arm]}
    b1: {duration: 1.5, effects: ["p0"], capabilities: [camera]}
    b2: {duration: 2, preconditions: ["p0"], effects: ["p1"]}
    b3: {duration: 1.5, resources: [left_arm, right_arm]}
    b4: {duration: 2, effects: ["p2"]}
    b5: {duration: 2, preconditions: ["!z1"], capabilities: [camera], suitability: 2}
    b6: {duration: 2}
    b7: {duration: 3, resources: [body, right_arm], capabilities: [camera]}
    b8: {duration: 2, preconditions: ["!z0"]}
    b9: {duration: 0.5, resources: [left_arm, right_arm], suitability: 2}
    b10: {duration: 3, preconditions: ["u3"], effects: ["p4"], resources: [left_arm]}
    b11: {duration: 3, preconditions: ["!z1"], effects: ["p5"], collaboration: joint, min_agents: 3, max_agents: 3}
    b12: {duration: 2, resources: [body, left_arm]}
    m0: {kind: maintain, condition: h0, duration: 2, resources: [right_arm], capabilities: [lift]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [0, 4]}
  - {id: r2, capabilities: [lift], position: [5, 4], speed: 2}
  - {id: r3, capabilities: [camera], speed: 0.5}
events:
  - {at: 3, set: {h0: false}}
clock: {kind: virtual}
seed: 829
