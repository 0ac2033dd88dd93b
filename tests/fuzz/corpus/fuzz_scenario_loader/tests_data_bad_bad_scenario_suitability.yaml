# expect: bad_scenario_suitability.yaml:5:5: error: robot 'r1' gives a suitability for 'fly', which is no behavior of the task
scenario: suits
task: {task: t, tree: a THEN b}
robots:
  - id: r1
    suitability: {a: 2, fly: 3}
