# expect: bad_scenario_rules_decay.yaml:6:12: error: 'd' of 'rules' is 1.5: expected a number in [0, 1]
scenario: ruled
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
rules: {d: 1.5}
