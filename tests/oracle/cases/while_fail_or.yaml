# Regression (fixed): a WHILE alternative of an OR fails while a teammate holds its condition;
# the OR turns to its other alternative (§3 OR ignores FAILED children; §4 a claim on a FAILED
# node counts for nothing; goals leaving ACTIVE tell peers).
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
