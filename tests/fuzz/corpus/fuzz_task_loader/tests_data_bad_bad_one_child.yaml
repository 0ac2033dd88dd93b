# expect: bad_one_child.yaml:4:3: error: OR node 0 has one child: a goal needs two or more
task: t
tree:
  or: [a]
