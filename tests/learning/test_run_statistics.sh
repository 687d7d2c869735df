#!/usr/bin/env bash
# run_statistics.py on three hand-made run folders, against figures worked out by hand:
#   a: solved at trial 2 after 40 + 40 + 37 steps (11.7 s at dt 0.1), wall file 100 s;
#   b: a solved random rollout (does not count), a constraint stop after 25 steps, solved at
#      trial 4 after 40 + 25 + 40 + 40 + 40 steps (18.5 s), no wall file: stage seconds 24 s;
#   c: never solved, wall file 50 s.
# Solved 2 of 3; Wilson 95% interval for 2/3: 20.8% .. 93.9%. Over the solved runs: first
# solved trial {2, 4}: median 3, quartiles 2.5 and 3.5; interaction {11.7, 18.5}: median 15.1,
# quartiles 13.4 and 16.8; wall {100, 24}: median 62, quartiles 43 and 81.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

header='trial,iteration,data_points,predicted_cost,real_cost,final_cost,steps,solved,train_seconds,learn_seconds,rollout_seconds,optimiser_iterations,evaluations'
make_run() {  # name, then rows
  local dir=$tmp/$1
  shift
  mkdir -p "$dir"
  printf 'plant:\n  type: pendulum\n  sampling_time: 0.1\n' >"$dir/scenario.yaml"
  { echo '# pilco run: one row per trial; empty fields do not apply'; echo "$header"; printf '%s\n' "$@"; } >"$dir/trials.csv"
}
make_run a '0,0,0,,40,1,40,0,,,0.1,0,0' '1,1,40,30,35,1,40,0,1,2,0.1,10,20' '2,2,80,20,15,0.1,37,1,1,2,0.1,10,20'
echo 100 >"$tmp/a.wall"
make_run b '0,0,0,,40,0.1,40,1,,,0,0,0' '1,1,40,30,35,1,25,0,1,2,0.5,10,20' '2,2,65,30,35,1,40,0,1,3,0.5,10,20' \
  '3,3,105,30,35,1,40,0,2,4,0.5,10,20' '4,4,145,20,15,0.1,40,1,2,7,0.5,10,20'
make_run c '0,0,0,,40,1,40,0,,,0,0,0' '1,1,40,30,35,1,40,0,1,2,0,10,20'
echo 50 >"$tmp/c.wall"

out=$(python3 "$here/run_statistics.py" "$tmp/a" "$tmp/b" "$tmp/c")
echo "$out"
expect() {
  if ! grep -qF -- "$1" <<<"$out"; then
    echo "FAILED: expected a line with: $1" >&2
    exit 1
  fi
}
expect "solved: 2 of 3 (67%), 95% interval 21% .. 94%"
expect "first solved trial   median 3, quartiles 2.5 .. 3.5"
expect "interaction time     median 15.1 s, quartiles 13.4 s .. 16.8 s"
expect "wall time            median 62 s, quartiles 43 s .. 81 s"
grep -E "/a +3 +2 +11.7 +100$" <<<"$out" >/dev/null || { echo "FAILED: run a's line" >&2; exit 1; }
grep -E "/b +5 +4 +18.5 +24$" <<<"$out" >/dev/null || { echo "FAILED: run b's line" >&2; exit 1; }
grep -E "/c +2 +- +- +50$" <<<"$out" >/dev/null || { echo "FAILED: run c's line" >&2; exit 1; }
# A folder without trials is an error, not a silent zero.
mkdir -p "$tmp/empty"
printf 'plant:\n  sampling_time: 0.1\n' >"$tmp/empty/scenario.yaml"
echo "$header" >"$tmp/empty/trials.csv"
if python3 "$here/run_statistics.py" "$tmp/empty" 2>/dev/null; then
  echo "FAILED: a run without trials was accepted" >&2
  exit 1
fi
echo "run statistics: all checks passed"
