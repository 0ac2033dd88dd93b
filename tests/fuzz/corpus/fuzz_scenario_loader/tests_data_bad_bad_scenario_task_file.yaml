# expect: bad_mixed_ops.yaml:3:14: error: mixed THEN and OR at 3:14: add parentheses
scenario: bad_task_by_path
task: bad_mixed_ops.yaml
robots:
  - {id: r1}
