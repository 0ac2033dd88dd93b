# expect: bad_scenario_rules_unknown_key.yaml:6:17: error: unknown key 'betta' in 'rules': did you mean 'beta'?
scenario: ruled
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
rules: {d: 0.5, betta: 1}
