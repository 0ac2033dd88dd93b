scenario: by_path
task: tea_and_sandwich.yaml
robots: [{id: r1, capabilities: [arm, gripper]}, {id: r2, capabilities: [arm]}]
