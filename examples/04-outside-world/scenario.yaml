# Robots driven by their own controllers, and a command: nothing here is simulated by teamtree.
#   teamtree run examples/04-outside-world/scenario.yaml --serve 7400 --wait-controllers 2
#   python3 examples/04-outside-world/fake_robot.py --port 7400 --robot r1 --kinds goto,pick
#   build/examples/04-outside-world/asio_controller --port 7400 --robot r2 --kinds goto
# goto and pick are carried out by the controller of the robot that takes them (kind:
# external); only r1's controller can pick. beep runs a program on the robot that takes it.
scenario: fetch_and_announce
task:
  task: fetch_and_announce
  tree: "goto(shelf) THEN (pick(cup) AND beep(ready)) THEN goto(to=table, duration=0.2)"
  goals: {"0": fetch_and_announce, "0.1": at_the_shelf}
  behaviors:
    goto: {kind: external, params: {to: null, duration: 0.3}}
    pick: {kind: external, params: {what: null}, effects: [holding]}
    beep: {kind: command, command: [sh, "{dir}/beep.sh", "{word}"], params: {word: null, dir: .}, timeout: 10}
robots: [{id: r1}, {id: r2}]
world:
  host: 127.0.0.1
  port: 27400
clock: {kind: real}
