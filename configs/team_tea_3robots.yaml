# Three robot processes on tea-and-sandwich, on this machine (teamtree launch, or by hand:
# `teamtree certs F` once, then `teamtree world --team F` and `teamtree robot --team F --id rN`
# for each robot; the certificates go to team_tea_3robots.certs/ beside this file).
# Ports: the world on 27100, robot rN on 27100 + N (world port + 1 + rank).
team: tea_trio
task: tea_and_sandwich.yaml
robots:
  - {id: r1, position: [0, 0]}
  - {id: r2, position: [-2, 1]}
  - {id: r3, position: [2, 0]}
world:
  host: 127.0.0.1
  port: 27100
  predicates: {cup_on_table: false, bread_down: false, meat_in_fridge: true}
  objects: {cup: [1, 0], sugar: [2, 1], teapot: [2, -1], bread: [-1, 0], fridge: [-3, 2]}
clock: {kind: real, speed: 20}
seed: 1
