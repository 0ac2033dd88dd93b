# expect: bad_scenario_rules_lookahead_type.yaml:6:20: error: expected a whole number for 'lookahead' of 'rules'
scenario: ruled
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
rules: {lookahead: 1.5}
