# expect: bad_scenario_capability.yaml:7:5: error: behavior 'lift' needs capability 'arm' that no robot of scenario 'no_arms' has
scenario: no_arms
task:
  task: t
  tree: lift THEN drop
  behaviors:
    lift: {capabilities: [arm]}
robots:
  - {id: r1, capabilities: [wheels]}
  - {id: r2}
