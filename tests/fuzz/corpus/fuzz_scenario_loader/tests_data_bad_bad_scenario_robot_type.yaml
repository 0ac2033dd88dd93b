# expect: bad_scenario_robot_type.yaml:5:24: error: expected [x, y] for 'position' of robot 'r1'
scenario: positions
task: {task: t, tree: a THEN b}
robots:
  - {id: r1, position: [1, 2, 3]}
