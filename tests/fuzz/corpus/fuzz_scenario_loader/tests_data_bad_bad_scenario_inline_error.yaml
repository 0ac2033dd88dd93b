# expect: bad_scenario_inline_error.yaml:5:17: error: mixed THEN and AND at 5:17: add parentheses
scenario: inline_bad
task:
  task: t
  tree: "a THEN b AND c"
robots:
  - {id: r1}
