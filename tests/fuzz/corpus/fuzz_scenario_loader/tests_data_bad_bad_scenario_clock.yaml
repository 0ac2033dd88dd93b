# expect: bad_scenario_clock.yaml:6:15: error: unknown clock 'fake': expected virtual or real
scenario: clocked
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
clock: {kind: fake}
