# expect: bad_missing_task.yaml:2:1: error: missing 'task': the task's name
tree: a THEN b
