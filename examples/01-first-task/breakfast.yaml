# A task: make toast and coffee, then serve both. Run it with examples/01-first-task/scenario.yaml.
task: breakfast
tree: "(toast AND coffee) THEN serve"
behaviors:
  toast:  {duration: 3, effects: [toast_ready]}
  coffee: {duration: 2, effects: [coffee_ready]}
  serve:  {duration: 1, preconditions: [toast_ready, coffee_ready]}
