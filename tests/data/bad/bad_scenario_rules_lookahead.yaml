# expect: bad_scenario_rules_lookahead.yaml:6:20: error: 'lookahead' of 'rules' is 1001: expected at most 1000
scenario: ruled
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
rules: {lookahead: 1001}
