# expect: bad_malformed_unclosed.yaml:4:1: error: malformed YAML: end of sequence flow not found
task: t
tree: [a, b
