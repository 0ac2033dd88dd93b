#!/usr/bin/env bash
# test.sh BUILD_DIR SOURCE_DIR: installs the build into a temporary prefix, builds this example
# against it with find_package(teamtree) (as tests/install/install_test.sh does for its
# consumer), runs it and checks its output; then checks that the user guide's excerpt of
# wave_team.cpp is the compiled file's text.
set -euo pipefail
build_dir="$1"
source_dir="$2"
here="$source_dir/examples/02-custom-behavior"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
# Times left out: the blocking job takes what it takes.
bash "$source_dir/examples/check_output.sh" "$here/expected.txt" '^\[|^outcome:' 's/^\[ *[0-9.]+\] //' -- "$work/build/wave_team" "$here/scenario.yaml"
bash "$source_dir/examples/check_excerpts.sh" "$source_dir/docs/user-guide.md" "$source_dir"
