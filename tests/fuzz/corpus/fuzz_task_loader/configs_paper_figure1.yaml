# The paper's first example (Fraser et al., Figure 1):
#   a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))
# Prefix: (THEN a (AND (OR b c) (THEN d e (WHILE f g)))).
# f runs while g is maintained, so they use different resources (one robot can do both).
task: paper_figure1
tree: "a THEN ((b OR c) AND (d THEN e THEN (f WHILE g)))"
goals: {"0": figure1, "0.1": middle, "0.1.1": dfg_chain}
defaults: {duration: 1}
behaviors:
  a: {duration: 2}
  b: {duration: 3}
  c: {duration: 1}
  d: {duration: 1}
  e: {duration: 2}
  f: {duration: 2, resources: [hand]}
  g: {kind: maintain, condition: g_holds, duration: 1, resources: [base]}
