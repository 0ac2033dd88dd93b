#!/usr/bin/env bash
# Regenerates the pictures of the docs from real runs, so that none is drawn by hand:
#   docs/images/gantt_tea.svg  the Gantt chart of configs/tea_and_sandwich_2robots.yaml (README,
#                              docs/user-guide.md "Gantt chart")
#   docs/images/live_view.png  the live view of the same team at the end of a real-clock run, in
#                              headless Chromium (tests/net/view_page_test.py; skipped without it)
# ctest view_gantt_cli_test fails when a committed picture differs from what the code draws now.
#
# Usage: scripts/make_images.sh [BUILD_DIR]     (default: build/; teamtree must be built there)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
teamtree="$build/apps/teamtree"
if [[ ! -x "$teamtree" ]]; then
  echo "make_images.sh: $teamtree is not built (ninja -C $build teamtree)" >&2
  exit 2
fi

cd "$root"
mkdir -p docs/images
# The virtual clock (the scenario's default) makes the run, hence the picture, the same each time.
"$teamtree" run configs/tea_and_sandwich_2robots.yaml -q --gantt docs/images/gantt_tea.svg
echo "wrote docs/images/gantt_tea.svg"
if command -v chromium >/dev/null; then
  python3 tests/net/view_page_test.py --teamtree "$teamtree" --out docs/images/live_view.png
  echo "wrote docs/images/live_view.png"
else
  echo "make_images.sh: no chromium: docs/images/live_view.png left as it is" >&2
fi
