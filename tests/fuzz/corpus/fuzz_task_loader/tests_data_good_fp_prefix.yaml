behaviors:
  # keys in another order, and comments
  g: {condition: q, kind: maintain}
  b: {capabilities: [arm], preconditions: [p], duration: 3}
  a: {effects: [p], duration: 2.0}
tree: "(THEN a, (AND (OR b c) (then d e (WHILE f g))))"   # prefix, with commas
task: fp_prefix_has_another_name
