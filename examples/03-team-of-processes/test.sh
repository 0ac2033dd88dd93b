#!/usr/bin/env bash
# test.sh TEAMTREE SOURCE_DIR: launches this example's team from a copy in a temporary
# directory (its certificates are made there, not in the source tree) on free ports (the file's
# may be taken on a shared machine) and checks the outcome and who did what.
set -euo pipefail
teamtree="$1"
source_dir="$2"
here="$source_dir/examples/03-team-of-processes"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# A world port whose next two ports are free too (the robots' ports: world + 1 + rank).
source "$source_dir/examples/free_port.sh"
port="$(free_port 3)" || { echo "no free ports"; exit 1; }
sed -E "s/^  port: [0-9]+$/  port: $port/" "$here/team.yaml" >"$work/team.yaml"
bash "$source_dir/examples/check_output.sh" "$here/expected.txt" "^team |^  r[0-9]+:" 's/, makespan .*//' -- \
  "$teamtree" launch "$work/team.yaml" --timeout 60
