# Two behaviors of kinds registered in wave_team.cpp: a robot plans its path, then waves.
scenario: custom_behavior
task:
  task: greet
  tree: "plan THEN wave"
  behaviors:
    plan: {kind: plan_path, object: door}
    wave: {kind: wave, duration: 2}
robots:
  - {id: r1, speed: 0.5}
world:
  predicates: {waved: false}
  objects: {door: [3, 0]}
clock: {kind: virtual}
