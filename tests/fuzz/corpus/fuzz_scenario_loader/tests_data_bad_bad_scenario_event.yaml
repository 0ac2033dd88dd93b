# expect: bad_scenario_event.yaml:7:10: error: 'at' of event 1 is -3: expected a number in [0, inf]
scenario: events
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
events:
  - {at: -3, set: {p: true}}
