# Not an open issue; beside joint_fail_or.yaml: an exclusive alternative of an OR fails for good
# on the one robot that runs it, and the OR turns to walk.
scenario: excl_fail_or
task:
  task: excl_fail_or
  tree: "carry OR walk"
  behaviors:
    carry: {duration: 1, failure_rate: 1, max_retries: 0}
    walk: {duration: 3}
robots:
  - {id: r1}
  - {id: r2}
clock: {kind: virtual}
seed: 1
