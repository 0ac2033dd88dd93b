# expect: bad_type_task_name.yaml:2:7: error: expected a string for 'task'
task: [t]
tree: a THEN b
