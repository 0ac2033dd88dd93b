task: aliases
tree:
  - and:
      - &left {then: [a, b], name: left}
      - or: ["c THEN d", e]
  - "(WHILE f g)"
goals: {"0.1": {name: right, collaboration: exclusive}}
defaults: &d {duration: 2, resources: [body]}
behaviors:
  a: *d
  g: {kind: maintain, condition: g_holds}
