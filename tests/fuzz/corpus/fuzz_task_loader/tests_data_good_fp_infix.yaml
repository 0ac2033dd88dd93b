# infix, keys in the usual order
task: fp_infix
tree: "a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))"
goals: {"0.1": middle}
behaviors:
  a: {duration: 2, effects: [p]}
  b: {duration: 3, preconditions: [p], capabilities: [arm]}
  g: {kind: maintain, condition: q}
