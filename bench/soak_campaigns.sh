#!/usr/bin/env bash
# Soak test of campaign resumption (issue #15 item 6): COUNT (default 50) short campaigns back to
# back, each killed at random moments — SIGKILL mostly, SIGTERM sometimes — and resumed with
# --resume until it completes; every campaign.json must be byte for byte the one of an
# uninterrupted campaign, every SIGTERM must exit 143, and the peak RSS of the processes must stay
# flat over the soak. Prints the kills, the checks and the RSS figures; exit 1 on any mismatch.
#   bench/soak_campaigns.sh [ANCAT] [COUNT] [SEED]
# One core (taskset -c 0), Release build; about 10-15 min for 50 campaigns on this machine.
set -uo pipefail
cd "$(dirname "$0")/.."
ancat=${1:-build/release/apps/ancat/ancat}
count=${2:-50}
RANDOM=${3:-1}
[ -x "$ancat" ] || { echo "soak: no ancat at $ancat (make release)"; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args=(examples/en50318-2002.toml --samples 4 --seed 7 --speeds 200,250 --set layout.span_count=3
      --set mesh.element_length_m=1.0 --set run.distance_m=30 --set run.formulation=linearised
      --set damping.measurements=examples/damping-measurements-example.csv)
rss_of() { sed -n 's/^rss_kb \([0-9]*\)$/\1/p' "$1" | tail -1; }
run_timed() {  # run_timed LOG ARGS...: ancat mc under /usr/bin/time, in the background; pid in $child
  /usr/bin/time -f "rss_kb %M" -o "$1" taskset -c 0 "$ancat" mc "${@:2}" >/dev/null 2>"$1.err" &
  child=$!
}

start=$(date +%s)
run_timed "$work/ref.time" "${args[@]}" --out "$work/ref"
wait "$child" || { echo "soak: the uninterrupted campaign failed"; cat "$work/ref.time.err"; exit 1; }
reference_wall=$(($(date +%s) - start))
reference_rss=$(rss_of "$work/ref.time")
echo "uninterrupted campaign: ${reference_wall} s, peak RSS ${reference_rss} kB"

kills=0 terms=0 bad=0 mismatches=0
rss_list=()
for c in $(seq "$count"); do
  out=$work/c$c
  resume=()
  for attempt in $(seq 40); do
    run_timed "$work/c$c.$attempt.time" "${args[@]}" --out "$out" "${resume[@]}"
    # A random moment in (0, 1.2 × the campaign's wall time); one kill in five is a SIGTERM.
    delay=$(awk -v r=$RANDOM -v w="$reference_wall" 'BEGIN { printf "%.2f", (r / 32768) * (w + 0.5) * 1.2 }')
    signal=KILL
    [ $((RANDOM % 5)) -eq 0 ] && signal=TERM
    sleep "$delay"
    victim=$(pgrep -P "$child" | head -1)  # /usr/bin/time's child: ancat itself (taskset execs it)
    if [ -n "$victim" ] && kill -0 "$victim" 2>/dev/null; then
      kill -s "$signal" "$victim" 2>/dev/null && { [ "$signal" = KILL ] && kills=$((kills + 1)) || terms=$((terms + 1)); }
    else
      signal=none
    fi
    wait "$child"
    code=$(awk '/exited with non-zero status/ {print $NF}' "$work/c$c.$attempt.time")
    [ -z "$code" ] && grep -q "terminated by signal 9" "$work/c$c.$attempt.time" && code=137
    [ -z "$code" ] && code=0
    rss_list+=("$(rss_of "$work/c$c.$attempt.time")")
    if [ "$signal" = TERM ] && [ "$code" -ne 143 ] && [ "$code" -ne 0 ]; then
      echo "campaign $c: SIGTERM gave exit $code, expected 143"; bad=$((bad + 1))
    fi
    if [ "$code" -eq 0 ] && [ -s "$out/campaign.json" ]; then break; fi
    [ "$code" -ne 137 ] && [ "$code" -ne 143 ] && { echo "campaign $c: exit $code"; cat "$work/c$c.$attempt.time.err"; bad=$((bad + 1)); }
    resume=(--resume)
  done
  if ! cmp -s "$out/campaign.json" "$work/ref/campaign.json"; then
    echo "campaign $c: campaign.json differs from the uninterrupted one"; mismatches=$((mismatches + 1))
  fi
  printf 'campaign %2d: %2d start(s)\n' "$c" "$attempt"
  rm -rf "$out" "$work"/c$c.*
done
sorted=$(printf '%s\n' "${rss_list[@]}" | sort -n)
first=$(printf '%s\n' "${rss_list[@]:0:20}" | sort -n | tail -1)
last=$(printf '%s\n' "${rss_list[@]: -20}" | sort -n | tail -1)
echo "soak: $count campaigns, $kills SIGKILL and $terms SIGTERM, $mismatches campaign.json mismatch(es), $bad bad exit(s)"
echo "peak RSS over $((${#rss_list[@]})) processes: min $(echo "$sorted" | head -1) kB, max $(echo "$sorted" | tail -1) kB;" \
     "largest of the first 20 $first kB, of the last 20 $last kB (uninterrupted: $reference_rss kB)"
[ "$mismatches" -eq 0 ] && [ "$bad" -eq 0 ] && [ "$kills" -ge 20 ] || exit 1
echo "soak passed"
