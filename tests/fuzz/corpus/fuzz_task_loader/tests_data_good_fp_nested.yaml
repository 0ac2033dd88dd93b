task: fp_nested
behaviors:
  b:
    preconditions: [p]
    duration: 3
    capabilities: [arm]
  a:
    duration: 2
    effects: [p]
  g:
    kind: maintain
    condition: q
tree:
  then:
    - a
    - and:
        - or: [b, c]
        - then: [d, e, {while: [f, g]}]
      name: another_goal_name
