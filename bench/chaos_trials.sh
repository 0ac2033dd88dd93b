#!/bin/bash
# The fault trials of README "Faults, measured": 100 trials of each kind on the chaos team,
# Release build, TLS (the default). Usage: bench/chaos_trials.sh [BUILD_DIR] [TRIALS] [SEED]
# Writes bench/results/chaos_<kind>.json and prints each trial's line and the summaries.
set -u
cd "$(dirname "$0")/.."
build=${1:-build}
trials=${2:-100}
seed=${3:-2026}
mkdir -p bench/results
rc=0
for kind in kill stop restart; do
  "$build/apps/teamtree" chaos configs/team_chaos_4robots.yaml --trials "$trials" --kind "$kind" --seed "$seed" \
    --json "bench/results/chaos_$kind.json" --out "/tmp/teamtree-chaos-$kind" || rc=1
done
exit $rc
