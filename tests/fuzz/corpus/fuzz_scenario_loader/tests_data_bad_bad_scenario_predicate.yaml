# expect: bad_scenario_predicate.yaml:7:34: error: expected true or false for predicate 'door' in 'world.predicates'
scenario: world
task: {task: t, tree: a THEN b}
robots:
  - {id: r1}
world:
  predicates: {open: true, door: [1]}
