# Two robot processes and a world process carry out a delivery: each robot can do its own part
# only (a gripper, wheels), so who does what is fixed and the run ends the same way every time.
#   ./build/apps/teamtree launch examples/03-team-of-processes/team.yaml
# The launcher makes the team's certificates in team.certs/ beside this file the first time.
# Ports: the world on 27350, robot rN on 27350 + N (the world's port + 1 + rank).
team: delivery
task:
  task: delivery
  tree: "pick THEN (drive AND (wrap THEN label)) THEN drop"
  behaviors:
    pick:  {duration: 2, capabilities: [gripper]}
    wrap:  {duration: 1, capabilities: [gripper]}
    label: {duration: 1, capabilities: [gripper]}
    drive: {duration: 3, capabilities: [wheels]}
    drop:  {duration: 1, capabilities: [wheels]}
robots:
  - {id: r1, capabilities: [gripper]}
  - {id: r2, capabilities: [wheels]}
world:
  host: 127.0.0.1
  port: 27350
clock: {kind: real, speed: 10}   # across processes the clock is real: 10 world seconds a second
