# Regression (the oracle was wrong; random seed 20 of an earlier generator): a joint behavior b3
# (2 agents) inside an exclusive goal g0. r1 and r2 both chose b3 in one round; r1 acted first and
# claimed g0, so on r2 g0 yields (§2) and b3's input level is 0. The oracle took r2's level as its
# input plus r1's (§3 levels of joint nodes), accepted r2's start (suspended) and so engaged two
# agents: done at 4. The runtime refuses the start (§3: a leaf acts on the activation it
# receives; level 0 → refused, §5 Starting) and b3 waits for a second agent: stalled at 6.
# Oracle fixed (QUESTIONS.md Q17). Both: stalled, makespan 6.
scenario: random_20
task:
  task: random_20
  tree: "(THEN b0 b1 (WHILE b2 m0) (THEN b3 b4 b5 w6))"
  goals: {"0.3": {name: g0, collaboration: exclusive}}
  behaviors:
    b0: {duration: 0.5, capabilities: [camera]}
    b1: {duration: 0.5, effects: ["p0"], resources: [left_arm, right_arm], capabilities: [camera]}
    b2: {duration: 2, preconditions: ["p0"], effects: ["p1"], suitability: 2}
    m0: {kind: maintain, condition: h0, duration: 1, resources: [left_arm], suitability: 3}
    b3: {duration: 2, preconditions: ["p1"], resources: [right_arm], collaboration: joint, min_agents: 2, max_agents: 2, capabilities: [arm]}
    b4: {duration: 1.5, effects: ["p2", "!h0"]}
    b5: {duration: 1.5, preconditions: ["p0"]}
    w6: {kind: condition, condition: p0, resources: [sensor], capabilities: [camera], suitability: 2}
robots:
  - {id: r1, capabilities: [arm, camera], speed: 2}
  - {id: r2, capabilities: [arm, camera, lift], speed: 0.5}
  - {id: r3, capabilities: [camera], speed: 2}
world:
  predicates: {h0: true}
events:
  - {at: 6, set: {h0: false}}
clock: {kind: virtual}
seed: 20
