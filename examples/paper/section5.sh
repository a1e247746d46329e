#!/usr/bin/env bash
# The seed's Section V: Monte Carlo over the stochastic damping (examples/damping-measurements-
# example.csv, illustrative data) on examples/gardermoen-s25.toml, 300 samples per speed at
# 160-280 km/h, two pantographs, 0-20 Hz settings, linearised. Resumable: run it again with the same
# OUT_DIR to continue. OUT_DIR/campaign.json holds the boxplot and variance data behind Figures 13-18
# (quartiles, min, max, mean ± 3σ, variance, Monte Carlo error per speed, pantograph and statistic).
# Usage: examples/paper/section5.sh [OUT_DIR] [SAMPLES] [SPEEDS] [THREADS]
#   e.g. mpirun -n 8 examples/paper/section5.sh results/section5   (cluster: spread over ranks)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-results/section5}
samples=${2:-300}
speeds=${3:-160,190,220,250,280}
threads=${4:-2}
ancat=${ANCAT:-build/release/apps/ancat/ancat}
# ANCAT_EXAMPLE_SET="key=value ...": extra --set overrides for every run (CI runs the example short).
extra=(); for kv in ${ANCAT_EXAMPLE_SET:-}; do extra+=(--set "$kv"); done
resume=()
[ -f "$out/samples.jsonl" ] && resume=(--resume)
exec "$ancat" mc examples/gardermoen-s25.toml --samples "$samples" --speeds "$speeds" --threads "$threads" \
  --seed 2024 --out "$out" "${resume[@]}" --set run.formulation=linearised --set "analysis.spans=[6, 13]" \
  --set "damping.measurements=$PWD/examples/damping-measurements-example.csv" "${extra[@]}"
