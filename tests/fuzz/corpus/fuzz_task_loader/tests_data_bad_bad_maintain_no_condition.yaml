# expect: bad_maintain_no_condition.yaml:5:3: error: maintain behavior 'hold' needs a 'condition'
task: t
tree: a WHILE hold
behaviors:
  hold: {kind: maintain}
