#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang, ASan + UBSan) into build-fuzz/ and runs each one.
#   bash tools/fuzz.sh [SECONDS]   each target for SECONDS of wall time (default 60), for finding things
#   bash tools/fuzz.sh --runs N    each target for exactly N inputs (what CI runs: no wall-clock bound), from the
#                                  fixed libFuzzer seed FP_FUZZ_SEED (default 1), so a CI run can be repeated
#   bash tools/fuzz.sh --build     only build
#   ... [TARGET...]                after the above, only the targets named (e.g. fuzz_raster)
# Seeds come from the fixtures (tests/fixtures, tests/fuzz/seeds, maps/, and ../shared when present); each target's
# growing corpus is kept in build-fuzz/corpus/TARGET. A crash stops the script with the input saved in
# build-fuzz/findings/ (reproduce: build-fuzz/tests/fuzz/TARGET FILE). docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
mode=time; seconds=60; runs=0
case "${1:-}" in
  --runs) mode=runs; runs=${2:?--runs needs a count}; shift 2 ;;
  --build) mode=build; shift ;;
  "") ;;
  *) seconds=$1; shift ;;
esac
jobs=${FP_JOBS:-$(nproc)}
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
unity=(-DCMAKE_UNITY_BUILD="${FP_UNITY_BUILD:-OFF}")  # as in tools/build.sh
pch=(-DFP_PCH="${FP_PCH:-OFF}")  # as in tools/build.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DFP_FUZZ=ON -DFP_BUILD_GUI=OFF -DFP_BUILD_BENCH=OFF "${launcher[@]}" "${unity[@]}" "${pch[@]}" > /dev/null
targets=(fuzz_mission fuzz_waypoints fuzz_qgc_plan fuzz_obstacles_csv fuzz_obstacles_geojson fuzz_raster fuzz_tile)
cmake --build build-fuzz -j "$jobs" --target "${targets[@]}"
[ "$mode" = build ] && exit 0
[ $# -gt 0 ] && targets=("$@")

shared=$root/../shared
seed() {  # seed TARGET FILES...: copies the files that exist into the target's corpus
  local dir=build-fuzz/corpus/$1; shift
  mkdir -p "$dir"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/seed-$(basename "$f")"; done
  return 0
}
shopt -s nullglob
seed fuzz_mission tests/fixtures/*.json tests/fixtures/bad/*.json maps/*.mission.json "$shared"/scenes/*.json
seed fuzz_waypoints tests/fixtures/interop-bad/*.waypoints tests/fixtures/interop-cases/*.waypoints tests/fixtures/interop-cases/*.txt tests/fuzz/seeds/waypoints/* "$shared"/interop/*.waypoints "$shared"/interop/*.txt
seed fuzz_qgc_plan tests/fixtures/plan-bad/*.plan tests/fixtures/interop-cases/*.plan tests/fuzz/seeds/plan/* "$shared"/interop/*.plan
seed fuzz_obstacles_csv tests/fuzz/seeds/csv/* tests/fixtures/reproducers/*.csv
seed fuzz_obstacles_geojson tests/fuzz/seeds/geojson/*
mkdir -p build-fuzz/corpus/fuzz_raster build-fuzz/findings
# Small rasters: the sample DEM and orthophoto cut down to a few pixels, so mutations reach their structure.
gdal_translate -q -outsize 8 8 maps/orchard-dem.tif build-fuzz/corpus/fuzz_raster/seed-dem.tif
gdal_translate -q -outsize 6 6 -of PNG -co WORLDFILE=NO maps/orchard-ortho.tif build-fuzz/corpus/fuzz_raster/seed-ortho.png
rm -f build-fuzz/corpus/fuzz_raster/*.aux.xml
# fuzz_raster's own finding, kept as a seed: a Byte band with nodata -9999 (tests/fixtures/reproducers).
seed fuzz_raster tests/fixtures/reproducers/*.tif
# A tile as fetch-tiles decodes it: one small tile in each format a tile server sends, and issue 31's hostile
# answers (a VRT document, a GeoPackage with two raster tables, a PNG declaring 60,000 x 60,000 pixels).
mkdir -p build-fuzz/corpus/fuzz_tile
for f in PNG JPEG WEBP GTiff; do
  gdal_translate -q -outsize 16 16 -of $f maps/orchard-ortho.tif build-fuzz/corpus/fuzz_tile/seed-tile.${f,,}
done
rm -f build-fuzz/corpus/fuzz_tile/*.aux.xml build-fuzz/corpus/fuzz_tile/*.wld
seed fuzz_tile tests/fuzz/seeds/tile/* tests/fixtures/hostile-tiles/* tests/fixtures/reproducers/*.tif

# The paths handed to a target are absolute: fuzz_mission works in a folder of its own (it chdirs to an empty
# temporary folder, so a mission's relative DEM name cannot reach the repository's files).
# Input length bound per target: large enough for the biggest seed's structure, small enough to mutate quickly.
declare -A maxlen=([fuzz_mission]=16384 [fuzz_waypoints]=4096 [fuzz_qgc_plan]=12288 [fuzz_obstacles_csv]=2048
                   [fuzz_obstacles_geojson]=4096 [fuzz_raster]=16384 [fuzz_tile]=16384)
# Seconds one input may take before libFuzzer calls it a hang. fuzz_raster's is longer: a raster whose CRS is a
# dynamic datum (ITRF2014) sends PROJ searching its database for operations, about 4 s under ASan on an idle core
# and past 20 s on a loaded one; that is PROJ's work, not a hang (docs/reliability.md).
declare -A timeout=([fuzz_raster]=90)
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for t in "${targets[@]}"; do
  [ -n "${maxlen[$t]:-}" ] || { echo "fuzz: no target $t (the targets: ${!maxlen[*]})" >&2; exit 2; }
done
# One target: its run, then its stats or (found something) its log's end; what it printed goes to TARGET.out.
fuzz_one() {
  local t=$1 bound=(-max_total_time="$seconds") log=build-fuzz/findings/$1.log
  [ "$mode" = runs ] && bound=(-runs="$runs" -seed="${FP_FUZZ_SEED:-1}")
  echo "== $t ${bound[*]}"
  if ! build-fuzz/tests/fuzz/$t "${bound[@]}" -max_len="${maxlen[$t]}" -timeout="${timeout[$t]:-20}" -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$root/build-fuzz/findings/$t-" "$root/build-fuzz/corpus/$t" > "$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz: $t found a failing input (build-fuzz/findings/$t-*); log $log"
    return 1
  fi
  grep -E "^stat::number_of_executed_units|^Done [0-9]+ runs|^#[0-9]+.*DONE" "$log" | tail -2
}
# The targets FP_JOBS at a time (default: one per core): each is one process with its own corpus and log, and
# --runs fixes each one's inputs, so running them side by side changes nothing but the wall time.
failed=0 running=0
for t in "${targets[@]}"; do
  fuzz_one "$t" > "build-fuzz/findings/$t.out" 2>&1 &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while [ "$running" -gt 0 ]; do
  wait -n || failed=1
  running=$((running - 1))
done
for t in "${targets[@]}"; do cat "build-fuzz/findings/$t.out"; done
[ "$failed" -eq 0 ] || { echo "fuzz: a target found a failing input (above)" >&2; exit 1; }
