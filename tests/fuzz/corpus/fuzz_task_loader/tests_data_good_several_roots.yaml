task: two_roots
tree:
  - a THEN b
  - or: [c, d]
    name: pick
goals: {"0": first}
behaviors:
  a: {duration: 2}
  b: {duration: 2}
  c: {duration: 3}
