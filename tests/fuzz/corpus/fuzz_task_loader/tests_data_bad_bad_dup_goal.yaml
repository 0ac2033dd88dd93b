# expect: bad_dup_goal.yaml:6:3: error: duplicate goal name 'prep' (nodes 0.0 and 0.1)
task: t
tree: (a THEN b) AND (c THEN d)
goals:
  "0.0": prep
  "0.1": prep
