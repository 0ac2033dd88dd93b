# expect: bad_two_operators.yaml:5:3: error: node 0 has two operators: nest them instead
task: t
tree:
  then: [a, b]
  or: [c, d]
