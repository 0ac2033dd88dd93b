# Two robots make breakfast: they split the AND, then one serves.
#   ./build/apps/teamtree run examples/01-first-task/scenario.yaml
scenario: first_task
task: breakfast.yaml
robots:
  - {id: r1}
  - {id: r2}
world:
  predicates: {toast_ready: false, coffee_ready: false}
clock: {kind: virtual}   # world time jumps from event to event: the same output on every run
