# Two robots share tea-and-sandwich: they must split it, not take turns.
scenario: two_robots_tea_and_sandwich
task: tea_and_sandwich.yaml
robots:
  - {id: r1, position: [0, 0]}
  - {id: r2, position: [-2, 1]}
world:
  predicates: {cup_on_table: false, bread_down: false, meat_in_fridge: true}
  objects: {cup: [1, 0], sugar: [2, 1], teapot: [2, -1], bread: [-1, 0], fridge: [-3, 2]}
clock: {kind: virtual}
seed: 1
