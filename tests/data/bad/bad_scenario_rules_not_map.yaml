# expect: bad_scenario_rules_not_map.yaml:6:8: error: expected a map for 'rules'
scenario: ruled
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
rules: [0.5, 0.5, 1]
