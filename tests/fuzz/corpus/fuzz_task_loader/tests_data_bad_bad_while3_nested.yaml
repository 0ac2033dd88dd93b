# expect: bad_while3_nested.yaml:4:3: error: WHILE node 0 takes exactly two children (x and c), got 3
task: t
tree:
  while: [a, b, c]
