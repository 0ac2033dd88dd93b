# expect: bad_scenario_strict.yaml:5:19: error: behavior 'drop' is used in the tree but not described (the scenario is strict)
scenario: strict_one
task:
  task: t
  tree: lift THEN drop
  behaviors:
    lift: {duration: 2}
robots:
  - {id: r1}
strict: true
