#!/usr/bin/env bash
# learning_runs.sh end to end on a short run: two pendulum seeds, one iteration each, two at a
# time. Each seed gets its folder, log and wall time, and the summary covers both.
# Usage: test_learning_runs.sh PILCO
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
pilco=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=$(RUN_FLAGS= PILCO_THREADS= bash "$here/learning_runs.sh" -j 2 "$pilco" "$root/configs/pendulum.yaml" 1 3 4 -- "$tmp/runs")
echo "$out"
for seed in 3 4; do
  for f in "seed$seed/trials.csv" "seed$seed/policy_001.yaml" "seed$seed.log" "seed$seed.wall"; do
    [[ -s $tmp/runs/$f ]] || { echo "FAILED: $f missing" >&2; exit 1; }
  done
  # The random rollout and one learned trial.
  [[ $(grep -vc '^#' "$tmp/runs/seed$seed/trials.csv") -eq 3 ]] || { echo "FAILED: seed $seed's trials" >&2; exit 1; }
  grep -Eq "seed$seed +2 " <<<"$out" || { echo "FAILED: no line for seed $seed" >&2; exit 1; }
done
grep -Eq "^solved: [0-2] of 2 " <<<"$out" || { echo "FAILED: no summary" >&2; exit 1; }
# A bad argument is a usage error.
if bash "$here/learning_runs.sh" -j x "$pilco" "$root/configs/pendulum.yaml" 1 3 2>/dev/null; then
  echo "FAILED: -j x accepted" >&2
  exit 1
fi
echo "learning_runs.sh: all checks passed"
