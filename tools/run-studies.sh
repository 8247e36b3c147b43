#!/usr/bin/env bash
# The studies of docs/results.md are rerun, and the page written, by tools/results.sh; this name is kept for the
# pages that cite it. Usage: bash tools/run-studies.sh [OUT]
exec bash "$(dirname "$0")/results.sh" "$@"
