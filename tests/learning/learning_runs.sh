#!/usr/bin/env bash
# Long learning runs (not part of ctest): `pilco run --stop-when-solved` of one scenario for
# several seeds, then one line per seed: the trial that first solved the task (trial 0 is the
# first random rollout), the interaction time up to and including it (all trials so far, at the
# full horizon), and the run's wall-clock time.
#
# Usage: tests/learning/learning_runs.sh PILCO SCENARIO ITERATIONS SEED... [-- OUTDIR]
#   e.g. tests/learning/learning_runs.sh build/release/apps/pilco configs/cartpole.yaml 15 1 2 3 4 5
# Run folders go to OUTDIR (default: runs/learning-<scenario name>). RUN_FLAGS (default
# --stop-when-solved) are passed to `pilco run`; RUN_FLAGS= runs every iteration.
set -euo pipefail

if [[ $# -lt 4 ]]; then
  sed -n '2,8p' "$0" >&2
  exit 2
fi
pilco=$1
scenario=$2
iterations=$3
shift 3
seeds=()
outdir=""
while [[ $# -gt 0 ]]; do
  if [[ $1 == "--" ]]; then
    outdir=$2
    break
  fi
  seeds+=("$1")
  shift
done
name=$(basename "$scenario" .yaml)
outdir=${outdir:-runs/learning-$name}
mkdir -p "$outdir"

# The horizon and sampling time, for the interaction time of a trial.
effective=$("$pilco" check "$scenario" 2>/dev/null)
horizon=$(awk '/^learning:/{l=1} l && /^  horizon:/{print $2; exit}' <<<"$effective")
dt=$(awk '/^plant:/{p=1} p && /^  sampling_time:/{print $2; exit}' <<<"$effective")

printf '%-6s %-14s %-16s %-12s\n' seed first_solved interaction_s wall_s
for seed in "${seeds[@]}"; do
  dir=$outdir/seed$seed
  rm -rf "$dir"
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  "$pilco" run "$scenario" --seed "$seed" --iterations "$iterations" ${RUN_FLAGS---stop-when-solved} \
    --out "$dir" >"$dir.out" 2>"$dir.log"
  end=$(date +%s.%N)
  # trials.csv: trial,iteration,...,solved (8th column); the first solved policy trial.
  solved=$(awk -F, '!/^#/ && NR > 2 && $2 > 0 && $8 == 1 {print $1; exit}' "$dir/trials.csv")
  if [[ -n $solved ]]; then
    interaction=$(awk -v k="$solved" -v h="$horizon" -v dt="$dt" 'BEGIN {printf "%.1f", (k + 1) * h * dt}')
  else
    solved="not solved"
    interaction="-"
  fi
  printf '%-6s %-14s %-16s %-12s\n' "$seed" "$solved" "$interaction" "$(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.0f", b - a}')"
done
