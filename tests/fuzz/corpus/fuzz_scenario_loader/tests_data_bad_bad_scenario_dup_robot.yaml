# expect: bad_scenario_dup_robot.yaml:6:10: error: duplicate robot id 'r1' (first at line 5)
scenario: twins
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
  - {id: r1}
