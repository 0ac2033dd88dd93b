# expect: bad_scenario_object.yaml:7:5: error: behavior 'grab' refers to object 'cup' that the scenario's world does not place
scenario: objects
task:
  task: t
  tree: grab THEN drop
  behaviors:
    grab: {object: cup}
robots:
  - {id: r1}
world:
  objects: {plate: [1, 2]}
