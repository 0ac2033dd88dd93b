# expect: bad_scenario_missing_task_file.yaml:3:7: error: cannot open the task file
scenario: no_such_task
task: no_such_task.yaml
robots:
  - {id: r1}
