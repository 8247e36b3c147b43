#!/usr/bin/env bash
# Runs one QtTest suite for ctest so that a skip is reported as a skip (QtTest exits 0 when it skips, which ctest
# would count as passed; issue 30).
#   bash tests/qtest.sh [--except F1,F2] COMMAND...
# Exit status: the suite's own when it failed (77, its count of failures, becomes 1); 77, the tests' SKIP_RETURN_CODE,
# when it passed but skipped something (QtTest's "Totals: ... N skipped", N > 0); else 0. With --except, COMMAND is
# the suite alone and it runs every test function but those named (the ones another ctest test runs on a real X
# server); a name that is not one of its functions is an error, so a renamed function cannot drop out unseen.
set -uo pipefail
except=""
if [ "${1:-}" = --except ]; then except=$2; shift 2; fi
cmd=("$@")
if [ -n "$except" ]; then
  functions=$("${cmd[0]}" -functions) || { echo "qtest.sh: ${cmd[0]} -functions failed" >&2; exit 1; }
  IFS=, read -r -a left_out <<< "$except"
  for f in "${left_out[@]}"; do
    grep -qx "$f()" <<< "$functions" || { echo "qtest.sh: ${cmd[0]} has no test function $f" >&2; exit 1; }
  done
  while read -r f; do
    f=${f%()}
    [[ ",$except," == *",$f,"* ]] || cmd+=("$f")
  done <<< "$functions"
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"${cmd[@]}" 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
[ "$rc" -eq 77 ] && rc=1
[ "$rc" -ne 0 ] && exit "$rc"
grep -Eq '^Totals: [0-9]+ passed, [0-9]+ failed, [1-9][0-9]* skipped' "$log" && exit 77
exit 0
