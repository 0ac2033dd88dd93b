#!/usr/bin/env bash
# The fuzz targets as a test: configures tests/fuzz with clang (CXX=clang++) into BUILD_DIR,
# builds it and runs each target for SECONDS over its seed corpus (the corpus itself runs
# first: every regression case in it). Fails on any crash, sanitizer report, timeout or
# out-of-memory; skips (exit 77) when clang++ or its libFuzzer runtime is missing.
#   fuzz_test.sh SOURCE_DIR BUILD_DIR [SECONDS]
set -euo pipefail
source_dir="$1"
build_dir="$2"
seconds="${3:-20}"
skip=77

if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz_test skipped: clang++ not found (apt-get install clang libclang-rt-14-dev)"
  exit $skip
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf '#include <cstddef>\n#include <cstdint>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' \
  >"$work/probe.cpp"
if ! clang++ -fsanitize=fuzzer,address,undefined "$work/probe.cpp" -o "$work/probe" 2>"$work/probe.log"; then
  echo "fuzz_test skipped: clang++ cannot link -fsanitize=fuzzer (apt-get install libclang-rt-14-dev):"
  head -3 "$work/probe.log"
  exit $skip
fi

CXX=clang++ cmake -S "$source_dir/tests/fuzz" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE= >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$build_dir" -j "${FUZZ_BUILD_JOBS:-1}" >"$work/build.log" 2>&1 || { tail -50 "$work/build.log"; exit 1; }

for target in fuzz_parser fuzz_task_loader fuzz_scenario_loader fuzz_messages; do
  dict="$source_dir/tests/fuzz/yaml.dict"
  [[ $target == fuzz_parser ]] && dict="$source_dir/tests/fuzz/expr.dict"
  [[ $target == fuzz_messages ]] && dict=""
  mkdir -p "$work/$target"
  echo "== $target: ${seconds} s over tests/fuzz/corpus/$target"
  # New inputs go to the scratch directory (the first one), never into the source tree.
  if ! "$build_dir/$target" -max_total_time="$seconds" -rss_limit_mb=1024 -timeout=5 ${dict:+-dict="$dict"} \
      -artifact_prefix="$build_dir/$target-" -print_final_stats=1 \
      "$work/$target" "$source_dir/tests/fuzz/corpus/$target" >"$work/$target.log" 2>&1; then
    tail -60 "$work/$target.log"
    echo "FAILED: $target found a problem; the input is in $build_dir/$target-*"
    exit 1
  fi
  grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|Done)" "$work/$target.log" || true
done
echo "fuzz_test passed"
