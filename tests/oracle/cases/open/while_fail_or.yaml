# A WHILE alternative of an OR fails while a teammate holds its condition; the OR must turn to
# its other alternative (§2 goal status, §3 OR, §4 INACTIVE when a copy stops being ACTIVE).
scenario: while_fail_or
task:
  task: while_fail_or
  tree: "(pour WHILE hold) OR other"
  behaviors:
    pour: {duration: 1, failure_rate: 1, max_retries: 0}
    hold: {kind: maintain, condition: held, duration: 1}
    other: {duration: 3}
robots:
  - {id: r1}
  - {id: r2}
clock: {kind: virtual}
seed: 1
