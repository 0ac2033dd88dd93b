# expect: bad_reserved_predicate.yaml:5:36: error: a name in 'preconditions' of behavior 'a' starts with 'teamtree.done/', which is reserved for the runtime
task: reserved
tree: "a"
behaviors:
  a: {duration: 1, preconditions: [teamtree.done/0/1]}
