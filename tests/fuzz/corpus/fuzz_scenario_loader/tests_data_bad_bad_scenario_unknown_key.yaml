# expect: bad_scenario_unknown_key.yaml:5:1: error: unknown key 'robtos' in the scenario: did you mean 'robots'?
scenario: typo
task:
  {task: t, tree: a THEN b}
robtos:
  - {id: r1}
