#!/usr/bin/env bash
# test.sh TEAMTREE ASIO_CONTROLLER SOURCE_DIR: the example run twice against real controllers —
# in one process (`teamtree run --serve`) and as a team of processes (`teamtree world` and two
# `teamtree robot --serve`) — with the Python controller on r1 and the C++ one on r2.
set -euo pipefail
teamtree="$1"
asio_controller="$2"
here="$3/examples/04-outside-world"
work="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
source "$3/examples/free_port.sh"
check() {  # check FILE: the run is done and the work went where it could
  grep -q "^outcome: done" "$1" || { echo "not done:"; cat "$1"; exit 1; }
  grep -q "r1 start pick(cup)" "$1" || { echo "pick did not run on r1:"; cat "$1"; exit 1; }
  grep -q "beep(ready)" "$1" || { echo "beep did not run:"; cat "$1"; exit 1; }
}
sed "s#dir: \.#dir: $here#" "$here/scenario.yaml" >"$work/scenario.yaml"

# One process holds both robots.
port=$(free_port)
"$teamtree" run "$work/scenario.yaml" --serve "$port" --wait-controllers 2 >"$work/run.out" 2>&1 &
run=$!
python3 "$here/fake_robot.py" --port "$port" --robot r1 --kinds goto,pick >"$work/r1.out" 2>&1 &
pids+=($!)
"$asio_controller" --port "$port" --robot r2 --kinds goto >"$work/r2.out" 2>&1 &
pids+=($!)
wait "$run" || { echo "teamtree run failed:"; cat "$work/run.out"; exit 1; }
check "$work/run.out"
echo "one process: done"

# A team of processes: the world, and each robot serving its own controller.
world_port=$(free_port)
sed -i -E "s/^  port: [0-9]+$/  port: $world_port/" "$work/scenario.yaml"
"$teamtree" world --team "$work/scenario.yaml" --insecure >"$work/world.out" 2>&1 &
pids+=($!)
p1=$(free_port)
p2=$(free_port)
"$teamtree" robot --team "$work/scenario.yaml" --id r1 --insecure --serve "$p1" --wait-controllers 1 \
  >"$work/robot1.out" 2>&1 &
r1=$!
"$teamtree" robot --team "$work/scenario.yaml" --id r2 --insecure --serve "$p2" --wait-controllers 1 \
  >"$work/robot2.out" 2>&1 &
r2=$!
python3 "$here/fake_robot.py" --port "$p1" --robot r1 --kinds goto,pick >"$work/c1.out" 2>&1 &
pids+=($!)
"$asio_controller" --port "$p2" --robot r2 --kinds goto >"$work/c2.out" 2>&1 &
pids+=($!)
wait "$r1" || { echo "robot r1 failed:"; cat "$work/robot1.out"; exit 1; }
wait "$r2" || { echo "robot r2 failed:"; cat "$work/robot2.out"; exit 1; }
cat "$work/robot1.out" "$work/robot2.out" >"$work/team.out"
grep -q "outcome: done" "$work/robot1.out" || { echo "r1 not done:"; cat "$work/team.out"; exit 1; }
grep -q "outcome: done" "$work/robot2.out" || { echo "r2 not done:"; cat "$work/team.out"; exit 1; }
grep -q "start pick(cup)" "$work/robot1.out" || { echo "pick did not run on r1:"; cat "$work/team.out"; exit 1; }
echo "team of processes: done"
