#!/usr/bin/env bash
# Campaign throughput (issue #6 item 9): `ancat mc` on the Gardermoen case at 0-20 Hz settings
# (elements 0.25 m, dt 5e-4 s, linearised, the two pantographs over 150 m), 4 stochastic samples
# plus the two reference runs, on 1 process x 1 thread, 1 process x 2 threads and 2 MPI ranks x 1
# thread. Prints wall time and runs per hour. Usage: bench/mc_scaling.sh
set -euo pipefail
cd "$(dirname "$0")/.."
ancat=build/release/apps/ancat/ancat
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
args=(examples/gardermoen-s25.toml --samples 4 --seed 11 --set run.distance_m=150
      --set run.formulation=linearised --set damping.model=constant)
measure() {  # measure LABEL COMMAND...
  local label=$1
  shift
  local start end
  start=$(date +%s.%N)
  "$@" > "$out/log" 2>&1
  end=$(date +%s.%N)
  /usr/bin/python3 -c "
import sys; wall = float(sys.argv[2]) - float(sys.argv[1])
print(f'{sys.argv[3]:32s} wall {wall:7.1f} s   {6 * 3600 / wall:7.0f} runs/h')" "$start" "$end" "$label"
}
measure "1 process, 1 thread" "$ancat" mc "${args[@]}" --out "$out/a" --threads 1
measure "1 process, 2 threads" "$ancat" mc "${args[@]}" --out "$out/b" --threads 2
if command -v mpirun >/dev/null; then
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    measure "2 MPI ranks, 1 thread each" mpirun -n 2 --oversubscribe "$ancat" mc "${args[@]}" --out "$out/c"
  cmp "$out/a/campaign.json" "$out/c/campaign.json" && echo "campaign.json identical for 1 process and 2 ranks"
fi
cmp "$out/a/campaign.json" "$out/b/campaign.json" && echo "campaign.json identical for 1 and 2 threads"
