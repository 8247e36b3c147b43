#!/usr/bin/env bash
# Reproduces every study in docs/results.md into OUT (default: studies/). Takes a few minutes on 2 cores.
# ONLY=ready-to-fly runs just the last table (docs/results.md section 7).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-studies}
cli=build/app/formation-planner-cli
mkdir -p "$out"
all=gepso,gepso-paper,pso,pso-ldw,theta-pso,tlbo,cmaes,jde
paper=gepso,pso,theta-pso,tlbo
readings="gepso,gepso-paper,gepso+constriction=table,gepso+velocity_clamp_final_fraction=0.2,gepso+random_factors=up_to_rmax,gepso+random_velocity=other_particle,gepso+inertia=constant,gepso+inertia=paper_literal,gepso+initial_velocity=paper_literal"
# The orchard studies use the benchmark scene itself (its analytic terrain): docs/results.md's figures are for it.
# The bundled sample mission is the same orchard over its generated DEM, and gives figures a few hundredths apart.
orchard=${ORCHARD:-../shared/scenes/orchard.json}
if [ "${ONLY:-}" = ready-to-fly ]; then exec bash tools/ready-to-fly.sh "$out/ready-to-fly"; fi
$cli compare $orchard --runs 30 --algorithms $paper --out "$out/orchard-paper4-iterations" --quiet
$cli compare $orchard --runs 30 --algorithms $all --out "$out/orchard-iterations" --quiet
$cli compare $orchard --runs 30 --algorithms $all --evaluations 10100 --out "$out/orchard-evaluations" --quiet
$cli compare $orchard --runs 30 --algorithms $all --no-route-seed --out "$out/orchard-random-iterations" --quiet
$cli compare $orchard --runs 10 --algorithms $all --no-route-seed --evaluations 100000 --out "$out/orchard-random-1e5" --quiet
$cli compare $orchard --runs 30 --algorithms "$readings" --out "$out/orchard-gepso-readings" --quiet
for kind in dense-orchard hill-orchard; do
  $cli generate $kind --seed 1 --out "$out/$kind-1.json"
  $cli compare "$out/$kind-1.json" --runs 30 --algorithms $all --evaluations 10100 --out "$out/$kind-evaluations" --quiet
  $cli compare "$out/$kind-1.json" --runs 30 --algorithms "$readings" --out "$out/$kind-gepso-readings" --quiet
done
$cli generate farm --seed 2024 --out "$out/farm-2024.json"
$cli compare "$out/farm-2024.json" --runs 10 --algorithms $all --evaluations 10100 --out "$out/farm-evaluations" --quiet
# Scenes nobody tuned for, as the product plans them (docs/results.md section 7).
bash tools/ready-to-fly.sh "$out/ready-to-fly"
