team: t
task: /dev/zero
robots: [{id: r1}, {id: r1}]
