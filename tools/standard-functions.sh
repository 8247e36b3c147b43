#!/usr/bin/env bash
# docs/results.md's table of the optimisers on standard functions: runs tst_optimizers' standardFunctions (seeds 1-3
# per case, its budgets) and prints, per algorithm and case, the mean best it measured; the last row is random search
# with the evaluations and seeds of GEPSO's run, which the test computes for its yardstick.
# Usage: bash tools/standard-functions.sh [BUILD]   (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
QT_QPA_PLATFORM=offscreen "$build/tests/tst_optimizers" standardFunctions | python3 -c '
import re, sys
cases = ["sphere10", "sphere30", "rosenbrock10", "rosenbrock30", "rastrigin10", "rastrigin30"]
means, rand, order = {}, {}, []
for line in sys.stdin:
    m = re.search(r"standard-function (\S+) (\S+) mean (\S+) random (\S+)", line)
    if m:
        a, c, v, r = m.groups()
        if a not in means: order.append(a); means[a] = {}
        means[a][c] = v
        if a == "gepso": rand[c] = r
    if line.startswith("Totals:"): totals = line.strip()
print("| algorithm | sphere 10 | sphere 30 | Rosenbrock 10 | Rosenbrock 30 | Rastrigin 10 | Rastrigin 30 |")
print("|---|---|---|---|---|---|---|")
for a in order: print("| " + a + " | " + " | ".join(means[a].get(c, "-") for c in cases) + " |")
print("| random search | " + " | ".join(rand.get(c, "-") for c in cases) + " |")
print(totals, file=sys.stderr)
'
