# expect: bad_while3_prefix.yaml:3:9: error: WHILE at 3:9 takes exactly two children (x and c), got 3
task: t
tree: "(WHILE a b c)"
