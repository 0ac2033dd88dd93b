# expect: bad_collaboration.yaml:5:22: error: unknown collaboration 'jiont': expected exclusive, shared or joint (did you mean 'joint'?)
task: t
tree: a THEN b
behaviors:
  a: {collaboration: jiont}
