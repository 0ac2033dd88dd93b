# oracle_test virtual seed 386 (generator seed 386): behaviors of r3: runtime [b0 b3 w5 ], oracle [b0 b3 b3 w5 ]; behaviors of r4: runtime [b3 w7 ], oracle [w7 ]; rounds: runtime 13, oracle 16; 
# random scenario, seed 386
scenario: random_386
task:
  task: random_386
  tree: "(THEN (AND b0 b1) (OR b2 b3) b4 (AND b3 w5 b6 w7))"
  goals: {"0": {name: g0, collaboration: joint}}
  behaviors:
    b0: {duration: 2, preconditions: ["e1"], effects: ["p0"], resources: [left_arm], capabilities: [camera], object: o2}
    b1: {duration: 1.5}
    b2: {duration: 2, effects: ["p1"], capabilities: [camera]}
    b3: {duration: 0.5, object: o2}
    b4: {duration: 1.5, preconditions: ["i1"], effects: ["p2"]}
    w5: {kind: condition, condition: p2, resources: [sensor], capabilities: [camera], object: o0}
    b6: {duration: 1.5, preconditions: ["u3"], effects: ["p4"], resources: [body, left_arm], collaboration: joint, min_agents: 3, max_agents: 3, capabilities: [camera], object: o2}
    w7: {kind: condition, condition: e0, resources: [sensor]}
robots:
  - {id: r1, capabilities: [camera, lift], position: [3, 6]}
  - {id: r2, capabilities: [camera, lift], position: [5, 4]}
  - {id: r3, capabilities: [camera, lift]}
  - {id: r4, capabilities: [camera]}
world:
  predicates: {e0: false, e1: false, i0: true, i1: true}
  objects: {o0: [2, 4], o1: [4, 0], o2: [5, 5]}
events:
  - {at: 1, set: {e0: true}}
  - {at: 3, set: {e1: true}}
clock: {kind: virtual}
seed: 386
