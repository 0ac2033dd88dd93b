task: [not, a, name]
tree: {then: [a, {or: []}, {while: [x]}, {thn: [y, z]}]}
goals: {"0.9": g, "0.1": {name: a}}
behaviors:
  "bad name": {}
  a: {duration: -1, kind: "9", collaboration: joined, extra: 1}
