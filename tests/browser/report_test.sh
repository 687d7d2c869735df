#!/usr/bin/env bash
# The report in a real browser: a short cart-pole run (and an evaluation of its last policy)
# is drawn with `pilco report` and checked in headless Chromium by report_test.js.
# Usage: report_test.sh PILCO PLAYWRIGHT_CORE_DIR SCREENSHOT_DIR   (run in the project's root)
set -euo pipefail

pilco=$1
playwright=$2
shots=$3

chromium=$(command -v chromium || command -v chromium-browser || true)
node=$(command -v node || true)
[[ -n $chromium ]] || { echo "FAIL: no chromium on PATH; .ci/install-deps installs it" >&2; exit 1; }
[[ -n $node ]] || { echo "FAIL: no node on PATH; .ci/install-deps installs it" >&2; exit 1; }
major=$("$node" -p 'process.versions.node.split(".")[0]')
(( major >= 20 )) || { echo "FAIL: node $("$node" --version) is too old; playwright-core 1.66 needs Node.js 20 or newer" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Two iterations of a 2-second cart-pole: every chart has something to draw.
sed -e 's/^  horizon: 40 .*/  horizon: 20/' -e 's/^  iterations: 15 .*/  iterations: 2/' \
  -e 's/^    max_iterations: 150 .*/    max_iterations: 20/' configs/cartpole.yaml >"$work/cartpole.yaml"
grep -q '^  horizon: 20$' "$work/cartpole.yaml" || { echo "FAIL: configs/cartpole.yaml changed its layout" >&2; exit 1; }
"$pilco" run "$work/cartpole.yaml" --seed 1 --out "$work/run" --report >/dev/null 2>"$work/run.err" \
  || { cat "$work/run.err" >&2; exit 1; }
[[ -s $work/run/report.html ]] || { echo "FAIL: pilco run --report wrote no report" >&2; exit 1; }
"$pilco" evaluate "$work/cartpole.yaml" --model "$work/run/model_002.yaml" --policy "$work/run/policy_002.yaml" \
  --rollouts 2 --out "$work/evaluate" 2>/dev/null
"$pilco" report "$work/evaluate" 2>/dev/null
# A summary of two configurations of two runs each (short pendulum runs).
for horizon in 10 15; do
  for seed in 1 2; do
    "$pilco" run configs/pendulum.yaml --seed $seed --iterations 2 --set learning.horizon=$horizon \
      --set learning.optimiser.max_iterations=5 --out "$work/runs/pendulum-h$horizon-seed$seed" >/dev/null 2>&1
  done
done
"$pilco" summary "$work/runs" --report "$work/summary.html" >/dev/null 2>&1

rm -rf "$shots"
"$node" tests/browser/report_test.js "$playwright" "$chromium" "$shots" \
  "$work/run/report.html" "$work/evaluate/report.html:evaluate" "$work/summary.html:summary"
echo "screenshots: $shots"
