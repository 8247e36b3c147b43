#!/usr/bin/env bash
# Regenerates docs/results.md from today's code: builds, reruns every table of the page (the compare studies at their
# fixed seeds, the flight and ready-to-fly tables, the standard functions) into OUT, fills the tables and figures
# into docs/results.template.md's prose, stamps each table with the command and commit that made it, and checks
# every claim of the prose on the new figures (tools/results.py). A failed claim leaves docs/results.md as it was and
# exits 1, with the draft in OUT/results.md: then the template's prose is rewritten to say what the figures say.
# Usage: bash tools/results.sh [OUT]   (default OUT: studies/results; THREADS=N, default every core;
#        FP_NO_BUILD=1 uses build/ as it is)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-studies/results}
threads=${THREADS:-$(nproc)}
if [ -z "${FP_NO_BUILD:-}" ]; then cmake --build build -j "$threads" > /dev/null; fi
exec python3 tools/results.py --cli build/app/formation-planner-cli --out "$out" --threads "$threads"
