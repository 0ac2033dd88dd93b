# expect: bad_scenario_rules_beta.yaml:7:9: error: 'beta' of 'rules' is -0.1: expected a number in [0, 10]
scenario: ruled
task: {task: t, tree: a AND b}
robots:
  - {id: r1}
rules:
  beta: -0.1
