task: "block é"
tree: |
  (THEN a
     (OR b, c)
     (AND "d" e))
behaviors:
  a: {preconditions: ["!p", q], effects: [p], capabilities: arm, failure_rate: 0.5, max_retries: 3}
  b: {collaboration: joint, min_agents: 2, max_agents: 3, object: cup}
  c: {suitability: 2.5, kind: condition, condition: c_ok}
