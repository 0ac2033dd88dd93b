tree: &x {then: [a, *x]}
task: t
