task: unused
tree: a THEN b
behaviors:
  a: {duration: 2}
  spare: {duration: 3}
