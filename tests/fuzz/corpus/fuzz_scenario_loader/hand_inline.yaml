scenario: inline
task:
  task: t
  tree: "a THEN (b AND c)"
  behaviors:
    a: {duration: 1, capabilities: [arm], object: cup}
    b: {collaboration: joint}
robots:
  - {id: r1, capabilities: [arm], position: [0, 0], speed: 2, suitability: {a: 1.5}, kind: human}
  - {id: r2, host: 127.0.0.1, port: 47200}
world:
  predicates: {p: true, q: false}
  objects: {cup: [1, 2]}
  port: 47100
events:
  - {at: 1.5, set: {p: false}}
clock: {kind: real, speed: 100}
seed: 42
strict: false
stall_timeout: 2
