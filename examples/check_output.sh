#!/usr/bin/env bash
# check_output.sh EXPECTED KEEP SED -- COMMAND...: runs COMMAND and compares the lines of its
# output that match the extended regex KEEP, after the sed script SED, with the file EXPECTED.
# Only the stable lines are kept (outcome, who ran what); wall times and counters are not.
set -uo pipefail
expected="$1" keep="$2" script="$3"
shift 3
[[ "${1:-}" == "--" ]] && shift
out="$("$@" 2>&1)"
code=$?
actual="$(grep -E -- "$keep" <<<"$out" | sed -E -- "$script")"
if [[ "$actual" != "$(cat "$expected")" ]]; then
  echo "FAILED: the stable lines of '$*' differ from $expected (exit $code)"
  diff <(cat "$expected") <(echo "$actual")
  echo "--- whole output:"
  echo "$out"
  exit 1
fi
echo "$actual"
echo "stable lines as expected ($expected), exit $code"
exit "$code"
