# expect: bad_precondition_name.yaml:5:36: error: expected a name ([A-Za-z_][A-Za-z0-9_.-]*, '!' to negate) in 'preconditions' of behavior 'a'
task: t
tree: a THEN b
behaviors:
  a: {preconditions: [ok, "!fine", "1bad"]}
