task: nested
tree:
  then:
    - a
    - name: both
      collaboration: exclusive
      and:
        - "b OR c"
        - while: [d, e]
          description: keep e while d
    - f
behaviors:
  e: {kind: maintain, condition: e_holds}
