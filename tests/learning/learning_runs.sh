#!/usr/bin/env bash
# Long learning runs (not part of ctest): `pilco run --stop-when-solved` of one scenario for
# several seeds, JOBS of them at a time with the cores split between them, then one line per
# seed (the first solved trial, the interaction time up to it, the wall time) and the success
# statistics (run_statistics.py: success rate with its 95% interval, median and quartiles).
#
# Usage: tests/learning/learning_runs.sh [-j JOBS] PILCO SCENARIO ITERATIONS SEED... [-- OUTDIR]
#   e.g. tests/learning/learning_runs.sh -j 2 build/release/apps/pilco configs/cartpole.yaml 15 1 2 3 4 5
# Run folders go to OUTDIR (default: runs/learning-<scenario name>), seed S in OUTDIR/seedS
# with its stdout, log and wall time in OUTDIR/seedS.out, .log, .wall. Each run gets
# PILCO_THREADS = cores / JOBS (at least 1) unless PILCO_THREADS is set. RUN_FLAGS (default
# --stop-when-solved) are passed to `pilco run`; RUN_FLAGS= runs every iteration.
set -euo pipefail

usage() {
  sed -n '2,12p' "$0" >&2
  exit 2
}

jobs=1
if [[ ${1-} == "-j" ]]; then
  [[ $# -ge 2 && $2 =~ ^[1-9][0-9]*$ ]] || usage
  jobs=$2
  shift 2
fi
[[ $# -ge 4 ]] || usage
pilco=$1
scenario=$2
iterations=$3
shift 3
seeds=()
outdir=""
while [[ $# -gt 0 ]]; do
  if [[ $1 == "--" ]]; then
    outdir=${2-}
    break
  fi
  seeds+=("$1")
  shift
done
[[ ${#seeds[@]} -gt 0 ]] || usage
name=$(basename "$scenario" .yaml)
outdir=${outdir:-runs/learning-$name}
mkdir -p "$outdir"
here=$(cd "$(dirname "$0")" && pwd)

threads=${PILCO_THREADS:-$(( $(nproc) / jobs > 0 ? $(nproc) / jobs : 1 ))}

run_seed() {
  local seed=$1 dir=$outdir/seed$1 start end status=0
  rm -rf "$dir"
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  PILCO_THREADS=$threads "$pilco" run "$scenario" --seed "$seed" --iterations "$iterations" \
    ${RUN_FLAGS---stop-when-solved} --out "$dir" >"$dir.out" 2>"$dir.log" || status=$?
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN {printf "%.1f\n", b - a}' >"$dir.wall"
  if [[ $status -ne 0 ]]; then
    echo "seed $seed: pilco run exited with $status (see $dir.log)" >&2
  fi
  return "$status"
}

failed=0
running=0
for seed in "${seeds[@]}"; do
  if [[ $running -ge $jobs ]]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
  run_seed "$seed" &
  running=$((running + 1))
done
while [[ $running -gt 0 ]]; do
  wait -n || failed=1
  running=$((running - 1))
done

dirs=()
for seed in "${seeds[@]}"; do
  [[ -f $outdir/seed$seed/trials.csv ]] && dirs+=("$outdir/seed$seed")
done
if [[ ${#dirs[@]} -gt 0 ]]; then
  python3 "$here/run_statistics.py" "${dirs[@]}"
fi
exit "$failed"
