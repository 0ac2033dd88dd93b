# oracle_test virtual seed 1763 (generator seed 1763): makespan: runtime 11.5, oracle 11; rounds: runtime 20, oracle 19; 
# random scenario, seed 1763
scenario: random_1763
task:
  task: random_1763
  tree: "(AND (THEN (WHILE (AND b0 b1 b2) m0) (OR b3 b4) b5) (WHILE (THEN b6 b7 (AND b8 w9) (OR b10 b11)) m1))"
  goals: {"0.0.0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 0.5, preconditions: ["!z0"], effects: ["p0"], resources: [right_arm], object: o0}
    b1: {duration: 2, effects: ["p1"], resources: [left_arm], suitability: 2, object: o0}
    b2: {duration: 2, effects: ["p2"], capabilities: [lift], suitability: 2, object: o0}
    m0: {kind: maintain, condition: h0, duration: 3, resources: [left_arm], capabilities: [lift], suitability: 2}
    b3: {duration: 3, object: o0}
    b4: {duration: 0.5, preconditions: ["p2"], capabilities: [lift]}
    b5: {duration: 3, object: o0}
    b6: {duration: 2, effects: ["p3"], object: o0}
    b7: {duration: 0.5, resources: [left_arm, right_arm], object: o0}
    b8: {duration: 0.5}
    w9: {kind: condition, condition: i0, capabilities: [lift], suitability: 0.5}
    b10: {duration: 3, preconditions: ["p3"], resources: [body, left_arm]}
    b11: {duration: 2, effects: ["p4"], collaboration: joint, min_agents: 2, max_agents: 2, suitability: 3}
    m1: {kind: maintain, condition: h1, duration: 3}
robots:
  - {id: r1, capabilities: [lift], position: [5, 3]}
  - {id: r2, capabilities: [arm, lift], position: [0, 5]}
world:
  predicates: {e0: false, i0: true}
  objects: {o0: [1, 3]}
events:
  - {at: 1, set: {h0: false}}
  - {at: 4, set: {e0: true}}
clock: {kind: virtual}
seed: 1763
