# The paper's second example:
#   a THEN ((b THEN c) AND (d OR e OR (f WHILE g)))
# Prefix: (THEN a (AND (THEN b c) (OR d e (WHILE f g)))).
task: paper_example2
tree: "(THEN a (AND (THEN b c) (OR d e (WHILE f g))))"
defaults: {duration: 1}
behaviors:
  d: {duration: 4}
  e: {duration: 3}
  f: {duration: 1, resources: [hand]}
  g: {kind: maintain, condition: g_holds, duration: 1, resources: [base]}
