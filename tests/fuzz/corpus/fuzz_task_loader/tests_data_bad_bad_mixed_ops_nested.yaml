# expect: bad_mixed_ops_nested.yaml:6:13: error: mixed OR and AND at 6:13: add parentheses
task: t
tree:
  then:
    - a
    - "b OR c AND d"
