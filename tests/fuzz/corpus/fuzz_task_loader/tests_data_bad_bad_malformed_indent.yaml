# expect: bad_malformed_indent.yaml:6:3: error: malformed YAML: end of map not found
task: t
tree: a THEN b
behaviors:
    a: {duration: 2}
  b: {duration: 3}
