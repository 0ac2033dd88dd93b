# Ten robots race for `a OR b`: all are idle and able at the same instant; exactly one
# alternative runs to completion, once (no duplicates), whatever the clock.
scenario: ten_robots_race
task:
  task: race
  tree: "a OR b"
  behaviors:
    a: {duration: 3}
    b: {duration: 3}
robots:
  - {id: r1}
  - {id: r2}
  - {id: r3}
  - {id: r4}
  - {id: r5}
  - {id: r6}
  - {id: r7}
  - {id: r8}
  - {id: r9}
  - {id: r10}
clock: {kind: virtual}
seed: 7
