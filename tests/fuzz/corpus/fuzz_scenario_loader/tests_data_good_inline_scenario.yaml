scenario: inline_pair
task:
  task: inline_task
  tree: "fetch THEN (carry WHILE hold)"
  behaviors:
    fetch: {duration: 3, capabilities: [wheels]}
    carry: {duration: 6, collaboration: joint}
    hold: {kind: maintain, condition: held, duration: 1}
robots:
  - {id: a1, capabilities: [wheels]}
  - {id: a2}
strict: true
