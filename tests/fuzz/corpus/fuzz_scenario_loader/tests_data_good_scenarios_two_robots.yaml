# A scenario naming its task by a path relative to this file.
scenario: two_robots_tea
description: two arms, one cup
task: ../tea_task.yaml
robots:
  - {id: r1, capabilities: [arm], position: [0, 0]}
  - {id: r2, capabilities: [arm, gripper], position: [3, 0], speed: 0.5, suitability: {meat: 2}}
world:
  predicates: {cup_on_table: false, sugar_spilt: false}
  objects: {cup: [1, 0]}
events:
  - {at: 5, set: {cup_on_table: false}}
  - {at: 7.5, set: {sugar_spilt: true, cup_on_table: true}}
clock: {kind: real, speed: 100}
seed: 42
strict: false
stall_timeout: 2.5
