# expect: bad_malformed.yaml:3:19: error: malformed YAML: illegal flow end
task: t
tree: {then: [a, b}
