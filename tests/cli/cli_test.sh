#!/usr/bin/env bash
# Command-line tests of the pilco program: exit codes and messages on good and bad input.
# Usage: cli_test.sh PILCO CASE [ARG]   (one CASE per ctest entry, see tests/CMakeLists.txt)
# Runs in the project's root directory (configs/, schemas/, tests/data/ are relative to it).
set -uo pipefail

pilco=$1
case_name=$2
arg=${3:-}

available=(check list schema rollout train predict learn evaluate run report sweep summary export act check-gradients)
out=$(mktemp)
err=$(mktemp)
work=$(mktemp -d)
trap 'rm -rf "$out" "$err" "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  echo "--- stdout ---" >&2
  cat "$out" >&2
  echo "--- stderr ---" >&2
  cat "$err" >&2
  exit 1
}

# Runs pilco with the given arguments, keeps stdout/stderr, and sets $code.
run() {
  "$pilco" "$@" >"$out" 2>"$err"
  code=$?
}

# A run folder's file without its timings (seconds: ...) and comment lines.
timeless() {
  grep -v '^#' "$1" | sed -E 's/seconds: [0-9.e+-]+/seconds: -/g'
}

# Whether two run-folder files agree but for their timings and comments.
same_timeless() {
  cmp -s <(timeless "$1") <(timeless "$2")
}

expect_code() {
  [[ $code -eq $1 ]] || fail "expected exit code $1, got $code"
}

case $case_name in
  help)
    run --help
    expect_code 0
    for name in "${available[@]}"; do
      grep -Eq "^ +$name +[A-Z]" "$out" || fail "'$name' is not listed in --help"
      if grep -E "^ +$name " "$out" | grep -q "not available"; then
        fail "$name is marked as not available"
      fi
    done
    ;;
  unknown-option)
    run --no-such-option
    expect_code 2
    grep -q "no-such-option" "$err" || fail "the error does not name the unknown option"
    run check-gradients --no-such-option
    expect_code 2
    ;;
  bad-value)
    run check-gradients --horizon 0
    expect_code 2
    grep -q -- "--horizon" "$err" || fail "the error does not name --horizon"
    run check-gradients --train-points many
    expect_code 2
    run check-gradients --seed -1
    expect_code 2
    run --log-level loud check-gradients
    expect_code 2
    ;;
  no-subcommand)
    run
    expect_code 2
    grep -qi "subcommand" "$err" || fail "the error does not say a subcommand is needed"
    run no-such-command
    expect_code 2
    ;;
  version)
    run --version
    expect_code 0
    grep -Eq "^pilco [0-9]+\.[0-9]+\.[0-9]+$" "$out" || fail "--version does not print 'pilco X.Y.Z'"
    ;;
  check-gradients)
    run check-gradients --horizon 3
    expect_code 0
    grep -Eq "^block +derivative +max scaled error +result$" "$out" || fail "no table header"
    for block in "gp prediction" "policy" "cost" "propagation step" "horizon value"; do
      grep -q "^$block " "$out" || fail "no rows for '$block'"
    done
    grep -q "FAIL" "$out" && fail "a block failed"
    grep -Eq "^all [0-9]+ derivative blocks agree" "$out" || fail "no summary line"
    ;;
  check-gradients-fail)
    # An impossible tolerance: every row fails and the exit code says so.
    run check-gradients --horizon 1 --tolerance 1e-300
    expect_code 1
    grep -Eq "^horizon value +dJdp +[0-9.e+-]+ +FAIL$" "$out" || fail "no FAIL row"
    grep -Eq "^[0-9]+ of [0-9]+ derivative blocks disagree" "$out" || fail "no failure summary"
    ;;
  log-level)
    # Log messages go to stderr and obey --log-level; the table stays on stdout.
    run check-gradients --horizon 1 --log-level off
    expect_code 0
    [[ -s $err ]] && fail "--log-level off still wrote to stderr"
    grep -q "^horizon value " "$out" || fail "no table on stdout"
    run check-gradients --horizon 1 --log-level debug
    expect_code 0
    grep -q "\[debug\]" "$err" || fail "--log-level debug shows no debug messages"
    ;;
  check-scenarios)
    # Every shipped scenario is valid, and its effective form (every default filled in) is a
    # valid scenario that prints the same way again.
    for file in configs/*.yaml examples/*.yaml; do
      run check "$file"
      expect_code 0
      grep -q "^plant:" "$out" || fail "$file: no effective scenario printed"
      grep -v "^#" "$out" >"$work/effective.yaml"
      run check "$work/effective.yaml"
      expect_code 0
      diff <(grep -v "^#" "$out") "$work/effective.yaml" >/dev/null \
        || fail "$file: the effective scenario does not print the same way again"
      run check --quiet "$file"
      expect_code 0
      [[ -s $out ]] && fail "check --quiet printed something"
    done
    ;;
  list)
    run list
    expect_code 0
    for type in pendulum cart_pole pendubot double_pendulum cart_double_pendulum unicycle \
        rbf linear pendulum_distance cart_pole_distance double_pendulum_distance \
        cart_double_pendulum_distance unicycle_distance saturating quadratic linear hinge sum gp; do
      grep -Eq "^  $type$" "$out" || fail "'$type' is not listed"
    done
    grep -q "pole_length (a number > 0), default 0.5" "$out" || fail "no parameter line with bound and default"
    run list policy
    expect_code 0
    grep -q "^      log_hyper: D + 2 rows of E numbers" "$out" || fail "list policy does not show the rbf file layout"
    grep -q "^      bias: E numbers" "$out" || fail "list policy does not show the linear file layout"
    run list cost
    expect_code 0
    grep -q "keys of every cost type" "$out" || fail "list cost does not show the keys of every cost"
    grep -q "discount (a number > 0 and <= 1), default 1" "$out" || fail "list cost does not describe discount"
    grep -q "^  cart_pole$" "$out" && fail "list cost also lists plants"
    run list nonsense
    expect_code 2
    ;;
  schema)
    # The committed schemas are what the program generates (regenerate with
    # `pilco schema --out schemas/scenario.schema.json` and
    # `pilco schema --file sweep --out schemas/sweep.schema.json`,
    # `pilco schema --file policy --out schemas/policy.schema.json`,
    # `pilco schema --file model --out schemas/model.schema.json`).
    run schema
    expect_code 0
    diff "$out" schemas/scenario.schema.json >/dev/null \
      || fail "schemas/scenario.schema.json differs from 'pilco schema'; regenerate it"
    run schema --out "$work/s.json"
    expect_code 0
    cmp -s "$work/s.json" schemas/scenario.schema.json || fail "schema --out wrote something else"
    run schema --file sweep
    expect_code 0
    diff "$out" schemas/sweep.schema.json >/dev/null \
      || fail "schemas/sweep.schema.json differs from 'pilco schema --file sweep'; regenerate it"
    run schema --file policy
    expect_code 0
    diff "$out" schemas/policy.schema.json >/dev/null \
      || fail "schemas/policy.schema.json differs from 'pilco schema --file policy'; regenerate it"
    run schema --file model
    expect_code 0
    diff "$out" schemas/model.schema.json >/dev/null \
      || fail "schemas/model.schema.json differs from 'pilco schema --file model'; regenerate it"
    run schema --file sweeps
    expect_code 2
    ;;
  rollout-reproducible)
    # Same scenario and seed, same file; another seed, another file.
    for file in configs/*.yaml; do
      run rollout "$file" --seed 1 --out "$work/a.csv"
      expect_code 0
      run rollout "$file" --seed 1 --out "$work/b.csv"
      expect_code 0
      cmp -s "$work/a.csv" "$work/b.csv" || fail "$file: --seed 1 twice gave different files"
      run rollout "$file" --seed 2 --out "$work/c.csv"
      expect_code 0
      cmp -s "$work/a.csv" "$work/c.csv" && fail "$file: --seed 1 and --seed 2 gave the same file"
      grep -q "^step,time," "$work/a.csv" || fail "$file: no header row"
    done
    ;;
  rollout-options)
    # --no-noise: observed columns equal the latent ones.
    run rollout configs/cartpole.yaml --seed 3 --no-noise --horizon 5 --out "$work/quiet.csv"
    expect_code 0
    awk -F, '!/^#/ && NR > 0 && $1 != "step" { if ($3 != $8 || $4 != $9 || $5 != $10 || $6 != $11) bad = 1 }
             END { exit bad }' "$work/quiet.csv" || fail "--no-noise: observed and latent states differ"
    [[ $(grep -vc "^#" "$work/quiet.csv") -eq 7 ]] || fail "--horizon 5 did not give a header and 6 rows"
    # --start and --actions: replaying a rollout's actions from its start reproduces it.
    run rollout configs/cartpole.yaml --seed 4 --no-noise --start 0 0 0 0 --out "$work/first.csv"
    expect_code 0
    grep -q "^0,0,0,0,0,0," "$work/first.csv" || fail "--start 0 0 0 0 is not the first state"
    run rollout configs/cartpole.yaml --seed 5 --no-noise --start 0 0 0 0 --actions "$work/first.csv" --out "$work/replay.csv"
    expect_code 0
    diff <(grep -v "^#" "$work/first.csv") <(grep -v "^#" "$work/replay.csv") >/dev/null \
      || fail "replaying the actions did not reproduce the rollout"
    # --policy: a linear policy file; with zero weights and bias every action is 0.
    cat >"$work/policy.yaml" <<'YAML'
type: linear
inputs: [x, v, dtheta, sin(theta), cos(theta)]
max_control: [10]
weights: [[0, 0, 0, 0, 0]]
bias: [0]
YAML
    run rollout configs/cartpole.yaml --policy "$work/policy.yaml" --horizon 3 --out "$work/p.csv"
    expect_code 0
    awk -F, '!/^#/ && $1 != "step" && $7 != 0 { bad = 1 } END { exit bad }' "$work/p.csv" \
      || fail "a zero policy applied non-zero actions"
    # Stdout by default.
    run rollout configs/pendulum.yaml --horizon 2
    expect_code 0
    grep -q "^step,time,dtheta,theta,u,latent.dtheta,latent.theta,cost$" "$out" || fail "no CSV on stdout"
    # Bad requests: exit 2, a message, nothing written.
    run rollout configs/cartpole.yaml --start 0 0 0 --out "$work/bad.csv"
    expect_code 2
    grep -q "start state has 3 entries" "$err" || fail "no message for a wrong --start"
    [[ -e $work/bad.csv ]] && fail "a failed rollout wrote its output"
    run rollout configs/cartpole.yaml --policy "$work/missing.yaml"
    expect_code 2
    sed -i 's/sin(theta), cos(theta)/theta, cos(theta)/' "$work/policy.yaml"
    run rollout configs/cartpole.yaml --policy "$work/policy.yaml" --out "$work/bad.csv"
    expect_code 2
    grep -q "indices.policy_inputs" "$err" || fail "no message for a policy with other inputs"
    [[ -e $work/bad.csv ]] && fail "a failed rollout wrote its output"
    run rollout no/such/scenario.yaml
    expect_code 2
    grep -q "no/such/scenario.yaml" "$err" || fail "the error does not name the missing file"
    ;;
  broken)
    # Every file of the corpus: `check` and `rollout` exit 2 with the message in its
    # "# expect:" line, at a file:line:column position, and rollout writes nothing.
    count=0
    for file in tests/data/broken/*.yaml; do
      expected=$(sed -n 's/^# expect: //p' "$file")
      [[ -n $expected ]] || fail "$file has no '# expect:' line"
      run check "$file"
      expect_code 2
      grep -qF -- "$expected" "$err" || fail "$file: the message does not contain '$expected'"
      if [[ $(basename "$file") != empty_file.yaml ]]; then
        grep -Eq "$file:[0-9]+:[0-9]+: " "$err" || fail "$file: the message has no file:line:column"
      fi
      run rollout "$file" --out "$work/t.csv"
      expect_code 2
      [[ -e $work/t.csv ]] && fail "$file: rollout wrote its output"
      count=$((count + 1))
    done
    [[ $count -ge 20 ]] || fail "only $count broken files"
    ;;
  train-predict)
    # Train on three rollouts, predict a fourth; the model file has every part.
    for seed in 1 2 3 4; do
      run rollout configs/pendulum.yaml --seed $seed --horizon 30 --out "$work/r$seed.csv"
      expect_code 0
    done
    run train configs/pendulum.yaml --data "$work/r1.csv" "$work/r2.csv" "$work/r3.csv" --out "$work/model.yaml"
    expect_code 0
    grep -q "90 transitions from 3 files" "$err" || fail "train does not say what it trained on"
    grep -Eq "dtheta: noise std [0-9.e-]+, signal std [0-9.e-]+, signal-to-noise [0-9.e+]+" "$err" \
      || fail "no per-output diagnostics"
    for key in inputs outputs hyper_parameters training_inputs training_targets inducing_inputs diagnostics; do
      grep -q "^$key:" "$work/model.yaml" || fail "the model file has no '$key'"
    done
    run predict configs/pendulum.yaml --model "$work/model.yaml" --data "$work/r4.csv" --out "$work/pred.csv"
    expect_code 0
    grep -Eq "^dtheta +[0-9.e-]+ +[0-9.e-]+ " "$out" || fail "no error line for dtheta"
    grep -q "^trajectory,step,dtheta.observed,dtheta.mean,dtheta.std,theta.observed,theta.mean,theta.std$" "$work/pred.csv" \
      || fail "no prediction header"
    printf 'dtheta,sin(theta),cos(theta),u\n0,0,1,0\n0.5,0.1,0.99,1\n' >"$work/inputs.csv"
    run predict configs/pendulum.yaml --model "$work/model.yaml" --inputs "$work/inputs.csv"
    expect_code 0
    grep -q "^dtheta.mean,dtheta.std,theta.mean,theta.std$" "$out" || fail "no --inputs prediction header"
    # A sparse model (FITC, 20 inducing inputs for 90 points) says how much its inducing inputs
    # leave unexplained, in training and at the held-out inputs; the full GP has no such column.
    grep -q "uncovered" "$out" && fail "a full GP's prediction reports an uncovered share"
    run train configs/pendulum.yaml --set dynmodel.inducing_points=20 --data "$work/r1.csv" "$work/r2.csv" "$work/r3.csv" \
      --out "$work/fitc.yaml"
    expect_code 0
    grep -Eq "inducing inputs leave unexplained.*: dtheta [0-9.]+%, theta [0-9.]+%" "$err" \
      || fail "train does not report the inducing inputs' coverage"
    run predict configs/pendulum.yaml --set dynmodel.inducing_points=20 --model "$work/fitc.yaml" --data "$work/r4.csv"
    expect_code 0
    grep -Eq "^variable .* nlpd +uncovered$" "$out" || fail "no uncovered column for a FITC model"
    grep -Eq "^dtheta +[0-9.e-]+ +[0-9.e-]+ +[0-9.]+ +-?[0-9.]+ +[0-9.]+%$" "$out" || fail "no uncovered share for dtheta"
    # Bad input: exit 2, a message naming the file, nothing written.
    sed 's/^3,/3,nan,/' "$work/r1.csv" | sed '6s/,[^,]*$//' >"$work/bad.csv"
    run train configs/pendulum.yaml --data "$work/r2.csv" "$work/bad.csv" --out "$work/bad-model.yaml"
    expect_code 2
    grep -q "bad.csv:" "$err" || fail "the error does not name the bad trajectory file"
    [[ -e $work/bad-model.yaml ]] && fail "a failed train wrote a model"
    run train configs/cartpole.yaml --data "$work/r1.csv" --out "$work/bad-model.yaml"
    expect_code 2
    grep -q "no column 'x'" "$err" || fail "no message for a trajectory of another plant"
    [[ -e $work/bad-model.yaml ]] && fail "a failed train wrote a model"
    run train configs/pendulum.yaml --data "$work/missing.csv" --out "$work/bad-model.yaml"
    expect_code 2
    run predict configs/cartpole.yaml --model "$work/model.yaml" --data "$work/r4.csv"
    expect_code 2
    grep -q "are not the scenario's" "$err" || fail "no message for a model of another scenario"
    ;;
  learn-evaluate)
    # A model and a policy written by hand in the documented formats (pendulum: inputs
    # dtheta, sin(theta), cos(theta), u; outputs dtheta, theta).
    cat >"$work/model.yaml" <<'YAML'
inputs: [dtheta, sin(theta), cos(theta), u]
outputs: [dtheta, theta]
hyper_parameters:
  - [1.0, 0.5]
  - [0.0, 0.0]
  - [0.0, 0.0]
  - [0.5, 0.5]
  - [0.5, -1.0]
  - [-4.0, -4.0]
training_inputs:
  - [0.0, 0.0, 1.0, 0.0]
  - [0.5, 0.1, 0.99, 1.0]
  - [-0.5, -0.1, 0.99, -1.0]
  - [1.0, 0.3, 0.95, 2.0]
  - [-1.0, -0.3, 0.95, -2.0]
  - [2.0, 0.8, 0.6, 2.5]
training_targets:
  - [0.0, 0.0]
  - [0.2, 0.06]
  - [-0.2, -0.06]
  - [0.5, 0.12]
  - [-0.5, -0.12]
  - [0.4, 0.22]
inducing_inputs: []
YAML
    cat >"$work/start.yaml" <<'YAML'
type: linear
inputs: [dtheta, sin(theta), cos(theta)]
max_control: [2.5]
weights:
  - [0.1, -0.2, 0.05]
bias: [0.1]
YAML
    run learn configs/pendulum.yaml --model "$work/model.yaml" --policy "$work/start.yaml" --max-iterations 15 \
      --out "$work/learned.yaml"
    expect_code 0
    grep -Eq "J [0-9.e+-]+ -> [0-9.e+-]+ in [0-9]+ iterations, [0-9]+ evaluations" "$err" \
      || fail "learn does not report the objective, iterations and evaluations"
    grep -q "^type: linear" "$work/learned.yaml" || fail "the learned policy is not a linear policy file"
    # The config's fresh starts are RBF policies: a linear start is searched from alone.
    grep -q "no fresh starts: the scenario draws rbf policies" "$err" || fail "learn does not say why it skips fresh starts"
    run evaluate configs/pendulum.yaml --model "$work/model.yaml" --policy "$work/learned.yaml" --gradient \
      --rollouts 2 --out "$work/eval"
    expect_code 0
    for f in prediction.csv costs.csv summary.yaml gradient.yaml trial_000.csv trial_001.csv; do
      [[ -s $work/eval/$f ]] || fail "evaluate did not write $f"
    done
    grep -Eq "^expected_cost: [0-9.e+-]+$" "$work/eval/summary.yaml" || fail "no expected cost in the summary"
    grep -q "^step,time,mean.dtheta,mean.theta,cov.dtheta.dtheta,cov.dtheta.theta,cov.theta.theta,cost_mean,cost_std$" \
      "$work/eval/prediction.csv" || fail "wrong prediction header"
    grep -q "^step,time,predicted_cost_mean,predicted_cost_std,real_cost_mean,real_cost_std$" \
      "$work/eval/costs.csv" || fail "wrong costs header"
    # 41 rows for H = 40: steps 0..40.
    [[ $(grep -vc '^#' "$work/eval/prediction.csv") -eq 42 ]] || fail "the prediction does not have H + 1 rows"
    # The gradient file is a policy file of the same shape: learn can read it.
    grep -q "^weights:" "$work/eval/gradient.yaml" || fail "the gradient is not in the policy file layout"
    run evaluate configs/pendulum.yaml --model "$work/model.yaml" --policy "$work/eval/gradient.yaml" --out "$work/eval2"
    expect_code 0
    # The scenario's initial policy when none is given.
    run learn configs/pendulum.yaml --model "$work/model.yaml" --max-iterations 3 --out "$work/rbf.yaml"
    expect_code 0
    grep -q "^type: rbf" "$work/rbf.yaml" || fail "learn without --policy does not start from the scenario's RBF policy"
    # Bad input: exit 2, the file named, nothing written.
    run learn configs/cartpole.yaml --model "$work/model.yaml" --out "$work/bad.yaml"
    expect_code 2
    [[ -e $work/bad.yaml ]] && fail "a failed learn wrote a policy"
    sed 's/sin(theta), cos(theta)\]/sin(theta)]/' "$work/start.yaml" >"$work/wrong.yaml"
    run evaluate configs/pendulum.yaml --model "$work/model.yaml" --policy "$work/wrong.yaml" --out "$work/eval3"
    expect_code 2
    grep -q "wrong.yaml" "$err" || fail "the error does not name the bad policy file"
    [[ -e $work/eval3 ]] && fail "a failed evaluate created its folder"
    sed 's/- \[0.4, 0.22\]/- [0.4, .nan]/' "$work/model.yaml" >"$work/nan.yaml"
    run learn configs/pendulum.yaml --model "$work/nan.yaml" --out "$work/bad.yaml"
    expect_code 2
    grep -q "nan.yaml:" "$err" || fail "the error does not name the model file with NaN"
    ;;
  run-resume)
    # A small pendulum run: 15 steps, 2 iterations, 10 optimiser iterations.
    sed -e 's/^  horizon: 40 .*/  horizon: 15/' -e 's/^  iterations: 20/  iterations: 2/' \
      -e 's/^    max_iterations: 75/    max_iterations: 10/' -e '/^    fresh_starts/d' configs/pendulum.yaml >"$work/small.yaml"
    run run "$work/small.yaml" --seed 3 --out "$work/run"
    expect_code 0
    grep -Eq "^ *trial +iter +points +predicted +real +solved" "$out" || fail "no per-trial table header"
    [[ $(grep -Ec "^ +[0-9]+ +[0-9]+ +[0-9]+ " "$out") -eq 3 ]] || fail "not one line per trial"
    for f in run.yaml scenario.yaml trials.csv trial_000.csv trial_002.csv model_002.yaml policy_002.yaml \
      prediction_002.csv learning_002.yaml; do
      [[ -s $work/run/$f ]] || fail "the run folder has no $f"
    done
    run run "$work/small.yaml" --out "$work/run"
    expect_code 2
    grep -q "already holds a run" "$err" || fail "an existing run folder is not refused"
    run run --resume "$work/run" --iterations 3
    expect_code 0
    [[ $(grep -vc '^#' "$work/run/trials.csv") -eq 5 ]] || fail "--resume --iterations 3 did not add a trial"
    run run --resume "$work/run" "$work/small.yaml"
    expect_code 2
    run run
    expect_code 2
    # Ctrl-C: stops after saving, exit code 130, and the run resumes to the end.
    "$pilco" run configs/pendulum.yaml --iterations 2 --out "$work/int" >"$out" 2>"$err" &
    pid=$!
    for _ in $(seq 1 600); do
      grep -q "optimising" "$err" && break
      sleep 0.05
    done
    kill -INT $pid
    wait $pid
    code=$?
    expect_code 130
    grep -q "pilco run --resume" "$err" || fail "the interrupted run does not say how to resume"
    run run --resume "$work/int"
    expect_code 0
    [[ $(grep -vc '^#' "$work/int/trials.csv") -eq 4 ]] || fail "the resumed run did not finish its trials"
    ;;
  stages-reproduce-run)
    # `pilco train` and `pilco learn` are the run's own stages: given a run's trials, model and
    # policy, they write the run's next model and policy, byte for byte (timings and comments
    # aside), including the fresh random starts of the policy search of that iteration.
    sed -e 's/^  horizon: 40 .*/  horizon: 15/' -e 's/^  iterations: 20/  iterations: 2/' \
      -e 's/^    max_iterations: 75/    max_iterations: 10\n    fresh_starts: 1/' -e '/^    fresh_starts/d' configs/pendulum.yaml >"$work/small.yaml"
    grep -q "fresh_starts: 1" "$work/small.yaml" || fail "the test scenario has no fresh start"
    export PILCO_THREADS=2
    run run "$work/small.yaml" --seed 3 --out "$work/run"
    expect_code 0
    # The J values of iteration 2's search from its fresh start, as the run logged them.
    fresh_in_run=$(grep -o "iteration 2: search from the fresh 1 policy: J .*" "$err" | sed 's/^iteration 2: //')
    [[ -n $fresh_in_run ]] || fail "the run did not search from a fresh policy in iteration 2"
    run train "$work/small.yaml" --data "$work/run/trial_000.csv" "$work/run/trial_001.csv" \
      --init "$work/run/model_001.yaml" --out "$work/model_002.yaml"
    expect_code 0
    same_timeless "$work/run/model_002.yaml" "$work/model_002.yaml" \
      || fail "pilco train did not reproduce the run's model_002.yaml"
    run learn "$work/small.yaml" --seed 3 --iteration 2 --model "$work/run/model_002.yaml" \
      --policy "$work/run/policy_001.yaml" --out "$work/policy_002.yaml"
    expect_code 0
    grep -qF "$fresh_in_run" "$err" || fail "pilco learn's fresh start is not the run's: $fresh_in_run"
    same_timeless "$work/run/policy_002.yaml" "$work/policy_002.yaml" \
      || fail "pilco learn did not reproduce the run's policy_002.yaml"
    # Another iteration's fresh start is another random policy.
    run learn "$work/small.yaml" --seed 3 --iteration 7 --model "$work/run/model_002.yaml" \
      --policy "$work/run/policy_001.yaml" --out "$work/policy_other.yaml"
    expect_code 0
    grep -q "search from the fresh 1 policy" "$err" || fail "pilco learn did not search from a fresh policy"
    grep -qF "$fresh_in_run" "$err" && fail "--iteration 7 searched from iteration 2's fresh start"
    ;;
  environment-independent)
    # The same scenario and seed give the same bytes whatever the BLAS and OpenMP thread
    # variables and PILCO_THREADS say: one cart-pole iteration (random trial, training, a full policy
    # optimisation, trial) under each setting. Under a threaded BLAS (OpenBLAS) Ipopt's linear
    # algebra would otherwise round differently with 1 and 2 threads, and the optimisation
    # take another path. Likewise OpenBLAS's kernels, which it picks by CPU model: on a CPU with
    # AVX2 and FMA pilco runs with the Haswell kernels whatever OPENBLAS_CORETYPE says (the
    # Sandybridge kernels, which any such CPU can run, give another policy here otherwise).
    settings=("" "OPENBLAS_NUM_THREADS=1" "OPENBLAS_NUM_THREADS=2 OMP_NUM_THREADS=2 GOTO_NUM_THREADS=2"
      "OMP_NUM_THREADS=1 GOTO_NUM_THREADS=1" "PILCO_THREADS=1 OPENBLAS_NUM_THREADS=2")
    if grep -qw avx2 /proc/cpuinfo && grep -qw fma /proc/cpuinfo; then
      settings+=("OPENBLAS_CORETYPE=Sandybridge")
    fi
    for k in "${!settings[@]}"; do
      # shellcheck disable=SC2086
      env PILCO_THREADS=2 ${settings[$k]} "$pilco" run configs/cartpole.yaml --iterations 1 --seed 2 \
        --out "$work/run$k" >"$out" 2>"$err"
      code=$?
      expect_code 0
    done
    for ((k = 1; k < ${#settings[@]}; ++k)); do
      for f in "$work/run0"/trial_*.csv "$work/run0"/policy_*.yaml "$work/run0"/model_*.yaml \
        "$work/run0"/prediction_*.csv; do
        name=$(basename "$f")
        # Model files also record how long training took, and comments name the run folder;
        # every other byte must agree.
        cmp -s <(timeless "$f") <(timeless "$work/run$k/$name") || fail "$name differs under '${settings[$k]}'"
      done
    done
    ;;
  concurrent-runs)
    # Two runs into one folder, started together: one runs, the other is refused before it
    # writes anything; a --resume of the running one is refused too. The lock dies with its
    # holder, so the folder resumes after a kill.
    sed -e 's/^  horizon: 40 .*/  horizon: 15/' -e 's/^  iterations: 20/  iterations: 3/' \
      -e 's/^    max_iterations: 75/    max_iterations: 10/' -e '/^    fresh_starts/d' configs/pendulum.yaml >"$work/small.yaml"
    "$pilco" run "$work/small.yaml" --seed 1 --out "$work/run" >"$work/a.out" 2>"$work/a.err" &
    a=$!
    "$pilco" run "$work/small.yaml" --seed 2 --out "$work/run" >"$work/b.out" 2>"$work/b.err" &
    b=$!
    wait $a
    code_a=$?
    wait $b
    code_b=$?
    if [[ $code_a -eq 0 ]]; then winner=1 loser=b; else winner=2 loser=a; fi
    [[ $((code_a + code_b)) -eq 2 ]] || fail "expected one run to succeed and one to exit 2, got $code_a and $code_b"
    grep -Eq "in use by another pilco process|already holds a run" "$work/$loser.err" \
      || fail "the refused run does not say why: $(cat "$work/$loser.err")"
    grep -q "^seed: $winner$" "$work/run/run.yaml" || fail "run.yaml is not the winner's (seed $winner)"
    grep -q "^seed: $winner$" "$work/run/scenario.yaml" || fail "the folder's scenario.yaml does not show the run's seed"
    # A run that is still running cannot be resumed, nor written by evaluate.
    "$pilco" run --resume "$work/run" --iterations 30 >"$work/c.out" 2>"$work/c.err" &
    c=$!
    for _ in $(seq 1 600); do
      grep -q "optimising\|training" "$work/c.err" && break
      sleep 0.05
    done
    run run --resume "$work/run"
    expect_code 2
    grep -q "in use by another pilco process" "$err" || fail "a resume of a running run is not refused"
    kill -KILL $c
    wait $c
    run run --resume "$work/run" --iterations 4
    expect_code 0
    ;;
  outputs-are-not-inputs)
    # Every subcommand refuses an output that is one of its inputs, whatever path names it,
    # and leaves the input as it was.
    cp configs/pendulum.yaml "$work/s.yaml"
    cp "$work/s.yaml" "$work/s.orig"
    run rollout "$work/s.yaml" --out "$work/s.yaml"
    expect_code 2
    grep -q "is the SCENARIO input" "$err" || fail "rollout --out SCENARIO is not refused"
    cmp -s "$work/s.yaml" "$work/s.orig" || fail "the scenario was changed"
    run rollout "$work/s.yaml" --horizon 5 --out "$work/t.csv"
    expect_code 0
    cp "$work/t.csv" "$work/t.orig"
    ln -s "$work/t.csv" "$work/link.csv"
    for target in "$work/t.csv" "$work/./t.csv" "$work/link.csv"; do
      run train "$work/s.yaml" --data "$work/t.csv" --out "$target"
      expect_code 2
      grep -q "is the --data input" "$err" || fail "train --out $target is not refused"
    done
    cmp -s "$work/t.csv" "$work/t.orig" || fail "the data was changed"
    run train "$work/s.yaml" --data "$work/t.csv" --out "$work/m.yaml"
    expect_code 0
    run learn "$work/s.yaml" --model "$work/m.yaml" --out "$work/m.yaml" --max-iterations 2
    expect_code 2
    grep -q "is the --model input" "$err" || fail "learn --out MODEL is not refused"
    run predict "$work/s.yaml" --model "$work/m.yaml" --data "$work/t.csv" --out "$work/t.csv"
    expect_code 2
    run rollout "$work/s.yaml" --horizon 3 --actions "$work/t.csv" --out "$work/t.csv"
    expect_code 2
    cmp -s "$work/t.csv" "$work/t.orig" || fail "the data was changed"
    # Folders: evaluate refuses a run folder and a folder whose summary.yaml is its input;
    # run refuses a new run into the folder that holds its scenario as scenario.yaml.
    mkdir -p "$work/ev"
    cp "$work/m.yaml" "$work/ev/summary.yaml"
    run learn "$work/s.yaml" --model "$work/m.yaml" --out "$work/p.yaml" --max-iterations 2
    expect_code 0
    run evaluate "$work/s.yaml" --model "$work/ev/summary.yaml" --policy "$work/p.yaml" --out "$work/ev"
    expect_code 2
    grep -q "is in the output folder" "$err" || fail "evaluate into the folder of its input is not refused"
    mkdir -p "$work/r"
    cp "$work/s.yaml" "$work/r/scenario.yaml"
    run run "$work/r/scenario.yaml" --out "$work/r"
    expect_code 2
    grep -q "is in the output folder" "$err" || fail "run into the folder of its scenario is not refused"
    # An output that cannot be written is refused before any work.
    run train "$work/s.yaml" --data "$work/t.csv" --out "$work/missing/m.yaml"
    expect_code 2
    grep -q "no folder" "$err" || fail "a missing output folder is not reported"
    grep -q "training the dynamics model" "$err" && fail "train computed before checking its output"
    run learn "$work/s.yaml" --model "$work/m.yaml" --out "$work" --max-iterations 2
    expect_code 2
    grep -q "it is a folder, not a file" "$err" || fail "an output that is a folder is not reported"
    # An output that is a pipe (or a device such as /dev/stdout) would be replaced, not written.
    mkfifo "$work/pipe"
    run rollout "$work/s.yaml" --horizon 3 --out "$work/pipe"
    expect_code 2
    grep -q "not a regular file (for standard output, give -)" "$err" || fail "a pipe is replaced by an output"
    [[ -p $work/pipe ]] || fail "the pipe was replaced"
    ln -s "$work/m.yaml" "$work/latest.yaml"
    run learn "$work/s.yaml" --model "$work/m.yaml" --out "$work/latest.yaml" --max-iterations 2
    expect_code 2
    [[ -L $work/latest.yaml ]] || fail "a symbolic link was replaced"
    ;;
  evaluate-folder)
    # A second evaluation into the same folder leaves nothing of the first that it did not
    # write again: fewer rollouts remove the extra trial files, no --gradient the gradient.
    sed -e 's/^  horizon: 40 .*/  horizon: 10/' configs/pendulum.yaml >"$work/s.yaml"
    run rollout "$work/s.yaml" --out "$work/t.csv"
    run train "$work/s.yaml" --data "$work/t.csv" --out "$work/m.yaml"
    run learn "$work/s.yaml" --model "$work/m.yaml" --out "$work/p.yaml" --max-iterations 2
    run evaluate "$work/s.yaml" --model "$work/m.yaml" --policy "$work/p.yaml" --out "$work/ev" --rollouts 3 --gradient
    expect_code 0
    [[ -f $work/ev/trial_002.csv && -f $work/ev/gradient.yaml ]] || fail "the first evaluation's files are missing"
    run evaluate "$work/s.yaml" --model "$work/m.yaml" --policy "$work/p.yaml" --out "$work/ev" --rollouts 1
    expect_code 0
    [[ -f $work/ev/trial_000.csv ]] || fail "the second evaluation wrote no rollout"
    [[ ! -e $work/ev/trial_001.csv && ! -e $work/ev/trial_002.csv ]] || fail "stale trial files are left"
    [[ ! -e $work/ev/gradient.yaml ]] || fail "a stale gradient.yaml is left"
    ;;
  streams-and-options)
    # A failed write to standard output is an error, for every command that writes there.
    for args in "check configs/pendulum.yaml" "schema" "list" "rollout configs/pendulum.yaml --horizon 3" "--help"; do
      # shellcheck disable=SC2086
      "$pilco" $args >/dev/full 2>"$err"
      code=$?
      [[ $code -ne 0 ]] || fail "'$args' > /dev/full exits 0"
      grep -q "cannot write standard output" "$err" || fail "'$args' > /dev/full does not say so"
    done
    # Numeric options: a negative seed is not wrapped around, bounds are stated plainly.
    run rollout configs/pendulum.yaml --seed -1
    expect_code 2
    grep -q "'-1' is not a whole number from 0 to 18446744073709551615" "$err" || fail "a negative seed is not refused"
    run rollout configs/pendulum.yaml --horizon 1000000000
    expect_code 2
    grep -q "is not a whole number from 1 to 10000" "$err" || fail "an absurd horizon is not refused plainly"
    [[ $(wc -c <"$err") -lt 200 ]] || fail "the range message is too long: $(cat "$err")"
    run evaluate configs/pendulum.yaml --model configs/pendulum.yaml --policy configs/pendulum.yaml --out "$work/e" \
      --rollouts 100000
    expect_code 2
    # Messages carry the command's name once; check -q is silent on success.
    run run
    expect_code 2
    [[ $(grep -o "pilco run" "$err" | wc -l) -eq 1 ]] || fail "the prefix is doubled: $(cat "$err")"
    run check -q configs/pendulum.yaml
    expect_code 0
    [[ ! -s $out && ! -s $err ]] || fail "check -q printed something"
    # Inputs that are not regular files, or far too large, are refused at once.
    run check /dev/zero
    expect_code 2
    grep -q "not a regular file (a character device)" "$err" || fail "a device is read"
    run check configs
    expect_code 2
    grep -q "a directory, not a file" "$err" || fail "a directory is not reported as one"
    head -c 2000000 /dev/zero | tr '\0' '#' >"$work/big.yaml"
    run check "$work/big.yaml"
    expect_code 2
    grep -q "larger than 1 MiB" "$err" || fail "a huge scenario file is read"
    ;;
  bad-data)
    # Data that cannot belong to the scenario, or cannot give a model, is refused before any
    # training, naming the file and the row.
    run rollout configs/cartpole.yaml --horizon 5 --out "$work/cartpole.csv"
    run train configs/pendulum.yaml --data "$work/cartpole.csv" --out "$work/m.yaml"
    expect_code 2
    grep -q "cartpole.csv: column 'x' is not a variable of scenario 'pendulum'" "$err" \
      || fail "a cart-pole trajectory trains a pendulum model"
    run rollout configs/pendulum.yaml --horizon 5 --out "$work/t.csv"
    awk -F, 'BEGIN { OFS = "," } /^[0-9]/ && ++n == 3 { $4 = "1e300" } { print }' "$work/t.csv" >"$work/huge.csv"
    run train configs/pendulum.yaml --data "$work/huge.csv" --out "$work/m.yaml"
    expect_code 2
    grep -q "huge.csv: data row 3, column 'theta': 1e+300 is beyond" "$err" || fail "an absurd value is trained on"
    [[ ! -e $work/m.yaml ]] || fail "a model was written"
    # A model whose log length-scale underflows names the file and the entry.
    run train configs/pendulum.yaml --data "$work/t.csv" --out "$work/m.yaml"
    expect_code 0
    awk '/^hyper_parameters:/ { print; getline; sub(/\[[^,]*,/, "[-800,") } { print }' "$work/m.yaml" >"$work/m800.yaml"
    run learn configs/pendulum.yaml --model "$work/m.yaml" --out "$work/p.yaml" --max-iterations 2
    run evaluate configs/pendulum.yaml --model "$work/m800.yaml" --policy "$work/p.yaml" --out "$work/ev"
    expect_code 2
    grep -q "m800.yaml: hyper_parameters row 1 (log length-scale of dtheta), output dtheta: -800 is outside" "$err" \
      || fail "the bad hyper-parameter is not named"
    # A policy whose limit is above the scenario's is not applied.
    sed 's/^max_control: .*/max_control: [100]/' "$work/p.yaml" >"$work/p100.yaml"
    run rollout configs/pendulum.yaml --policy "$work/p100.yaml" --horizon 3
    expect_code 2
    grep -q "p100.yaml: max_control entry 1 is 100, above the scenario's limit 2.5" "$err" \
      || fail "a policy beyond the control limit is applied"
    # A trial file cut short is not resumed from.
    sed -e 's/^  horizon: 40 .*/  horizon: 10/' -e 's/^  iterations: 20/  iterations: 1/' \
      -e 's/^    max_iterations: 75/    max_iterations: 5/' -e '/^    fresh_starts/d' configs/pendulum.yaml >"$work/small.yaml"
    run run "$work/small.yaml" --out "$work/run"
    expect_code 0
    head -n -2 "$work/run/trial_000.csv" >"$work/cut.csv"
    mv "$work/cut.csv" "$work/run/trial_000.csv"
    run run --resume "$work/run" --iterations 2
    expect_code 2
    grep -q "trial_000.csv: 9 rows, but trials.csv records 10 steps for trial 0" "$err" \
      || fail "a shortened trial file is resumed from"
    # A state constraint that ends a rollout is named.
    run rollout configs/unicycle.yaml --seed 1 --out "$work/u.csv"
    expect_code 0
    grep -Eq "stopped by a state constraint: (theta|psif) = " "$err" || fail "the violated constraint is not named"
    ;;
  report)
    # pilco report: what it draws from a run folder, an unfinished run and an evaluate folder;
    # bad folders and files are refused with their names and nothing is written.
    report_data() {  # the JSON embedded in a report page
      python3 -c 'import json, re, sys
page = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r"<script type=\"application/json\" id=\"pilco-data\">(.*?)</script>", page, re.S)
print(json.dumps(json.loads(m.group(1))))' "$1"
    }
    sed -e 's/^  horizon: 40 .*/  horizon: 10/' -e 's/^  iterations: 20/  iterations: 2/' \
      -e 's/^    max_iterations: 75/    max_iterations: 5/' -e '/^    fresh_starts/d' configs/pendulum.yaml >"$work/small.yaml"
    run run "$work/small.yaml" --seed 2 --out "$work/run"
    expect_code 0
    run report "$work/run"
    expect_code 0
    [[ -s $work/run/report.html ]] || fail "no report.html in the run folder"
    report_data "$work/run/report.html" >"$work/data.json"
    python3 - "$work/data.json" <<'PY' || fail "the report's data do not describe the run"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["kind"] == "run" and d["complete"] is True, d["kind"]
assert d["scenario"]["plant_type"] == "pendulum" and d["scenario"]["state"] == ["dtheta", "theta"]
assert [t["trial"] for t in d["trajectories"]] == [0, 1, 2]
assert [p["iteration"] for p in d["predictions"]] == [1, 2] and [p["trial"] for p in d["predictions"]] == [1, 2]
assert [o["iteration"] for o in d["optimisation"]] == [1, 2]
opt = d["optimisation"][0]["table"]
assert opt["columns"] == ["search", "kept", "iteration", "evaluations", "J", "best_J", "seconds"]
best = [r[5] for r in opt["rows"]]
assert all(b >= a for a, b in zip(best[1:], best)), "best J never rises"
assert [m["iteration"] for m in d["model_errors"]] == [1, 2] and len(d["model_errors"][0]["rmse"]) == 2
assert d["notes"] == []
PY
    # The trace agrees with learning_001.yaml's figures.
    last_best=$(grep -v '^#' "$work/run/optimisation_001.csv" | tail -1 | cut -d, -f6)
    python3 -c "import sys, yaml; f = yaml.safe_load(open(sys.argv[1])); assert abs(f['predicted_cost'] - float(sys.argv[2])) <= 1e-9 * abs(f['predicted_cost']), (f, sys.argv[2])" \
      "$work/run/learning_001.yaml" "$last_best" || fail "optimisation_001.csv ends elsewhere than learning_001.yaml"
    # --out elsewhere; an output that is a folder or one of the run's files is refused.
    run report "$work/run" --out "$work/r.html"
    expect_code 0
    run report "$work/run" --out "$work/run/trials.csv"
    expect_code 2
    grep -q "trials.csv is the DIR input" "$err" || fail "an output over an input is not refused: $(cat "$err")"
    run report "$work/run" --out "$work"
    [[ $code -ne 0 ]] || fail "an output that is a folder is accepted"
    # An unfinished run is drawn as far as it goes.
    cp -r "$work/run" "$work/part"
    rm "$work/part/report.html" "$work/part/trial_002.csv" "$work/part/policy_002.yaml"
    head -n -1 "$work/part/trials.csv" >"$work/t" && mv "$work/t" "$work/part/trials.csv"
    run report "$work/part"
    expect_code 0
    report_data "$work/part/report.html" | python3 -c 'import json, sys
d = json.load(sys.stdin)
assert d["complete"] is False and "1 of 2 iterations" in d["notes"][0], d["notes"]
assert [t["trial"] for t in d["trajectories"]] == [0, 1]
assert [(p["iteration"], p["trial"]) for p in d["predictions"]] == [(1, 1), (2, None)]' \
      || fail "the unfinished run is not drawn as far as it goes"
    # Not a folder, not a run, a trial listed but missing, a corrupt file: exit 2, no report.
    run report "$work/nothing"
    expect_code 2
    grep -q "nothing: no such folder" "$err" || fail "a missing folder is not named"
    mkdir "$work/empty"
    run report "$work/empty"
    expect_code 2
    grep -q "neither a run folder (no run.yaml) nor a pilco evaluate output folder" "$err" || fail "a non-run folder is not refused"
    [[ ! -e $work/empty/report.html ]] || fail "a report was written for a folder that is not a run"
    cp -r "$work/run" "$work/broken" && rm "$work/broken/report.html" "$work/broken/trial_001.csv"
    run report "$work/broken"
    expect_code 2
    grep -q "trials.csv lists trial 1 but .*trial_001.csv is missing" "$err" || fail "a missing trial file is not named"
    [[ ! -e $work/broken/report.html ]] || fail "a report was written for a broken run"
    cp "$work/run/trial_001.csv" "$work/broken/trial_001.csv"
    sed -i '8s/,[^,]*$/,abc/' "$work/broken/trial_001.csv"
    run report "$work/broken"
    expect_code 2
    grep -q "trial_001.csv:8: column .*'abc' is not a number" "$err" || fail "a corrupt trial file is not named"
    [[ ! -e $work/broken/report.html ]] || fail "a report was written for a corrupt run"
    # An evaluate folder: drawn with the scenario it keeps, or with --scenario.
    run evaluate "$work/small.yaml" --model "$work/run/model_002.yaml" --policy "$work/run/policy_002.yaml" \
      --rollouts 2 --out "$work/ev"
    expect_code 0
    run report "$work/ev"
    expect_code 0
    report_data "$work/ev/report.html" | python3 -c 'import json, sys
d = json.load(sys.stdin)
assert d["kind"] == "evaluate" and [t["trial"] for t in d["trajectories"]] == [0, 1] and len(d["predictions"]) == 1' \
      || fail "the evaluate folder is not drawn"
    rm "$work/ev/scenario.yaml" "$work/ev/report.html"
    run report "$work/ev"
    expect_code 2
    grep -q "scenario.yaml is missing; give the evaluated scenario with --scenario" "$err" || fail "a missing scenario is not explained"
    run report "$work/ev" --scenario "$work/small.yaml"
    expect_code 0
    ;;
  sweep-parallel | sweep-slurm)
    # A sweep of 2 settings x 2 seeds of a short pendulum run, through GNU parallel or a
    # single-node Slurm started here; the summary; a sweep run again continues; another sweep
    # into the same folder is refused.
    cat >"$work/sweep.yaml" <<SWEEP
# two horizons x two seeds
scenarios: [$PWD/configs/pendulum.yaml]
seeds: [1, 2]
set: {learning.optimiser.max_iterations: 5}
grid:
  learning.horizon: [10, 15]
iterations: 2
SWEEP
    if [[ $case_name == sweep-slurm ]]; then
      tests/sweep/slurm_cluster.sh start "$work/slurm" >"$work/slurm.env" || fail "the Slurm cluster did not start"
      trap 'tests/sweep/slurm_cluster.sh stop "$work/slurm"; rm -rf "$out" "$err" "$work"' EXIT
      # shellcheck disable=SC1091
      source "$work/slurm.env"
      run sweep "$work/sweep.yaml" --out "$work/s" --scheduler slurm --wait -j 1
      expect_code 0
      # One job at a time gets every core: the task's CPUs, through SLURM_CPUS_PER_TASK.
      grep -q "cpus-per-task=$(nproc)" "$work/s/slurm.sbatch" || fail "the array script asks for other CPUs"
      grep -q ", $(nproc) thread" "$work/s/runs/pendulum-horizon-10-seed1/run.log" \
        || fail "the Slurm task did not run with its CPUs: $(head -2 "$work/s/runs/pendulum-horizon-10-seed1/run.log")"
      ls "$work/s/logs"/slurm-*_4.out >/dev/null 2>&1 || fail "no output of array task 4"
    else
      run sweep "$work/sweep.yaml" --out "$work/s" -j 2
      expect_code 0
      [[ $(wc -l <"$work/s/parallel.log") -eq 5 ]] || fail "GNU parallel did not run 4 jobs: $(cat "$work/s/parallel.log")"
    fi
    [[ $(wc -l <"$work/s/jobs.txt") -eq 4 ]] || fail "jobs.txt does not hold 4 jobs"
    for job in pendulum-horizon-10-seed1 pendulum-horizon-10-seed2 pendulum-horizon-15-seed1 pendulum-horizon-15-seed2; do
      [[ -f $work/s/runs/$job/policy_002.yaml ]] || fail "job $job did not finish"
      grep -q "overrides: \[learning.optimiser.max_iterations=5, learning.horizon=" "$work/s/runs/$job/run.yaml" \
        || fail "$job's run.yaml does not record its overrides"
    done
    grep -q "^  horizon: 15$" "$work/s/runs/pendulum-horizon-15-seed2/scenario.yaml" || fail "the override is not in the effective scenario"
    # The summary: two configurations of two finished runs each; their final costs are the runs'.
    python3 - "$work/s/summary.csv" "$work/s/runs" <<'PY' || fail "the summary does not describe the runs"
import csv, os, sys
rows = {r["configuration"]: r for r in csv.DictReader(open(sys.argv[1]))}
assert sorted(rows) == ["pendulum-horizon-10", "pendulum-horizon-15"], rows.keys()
for name, r in rows.items():
    assert (r["runs"], r["counted"]) == ("2", "2"), r
    finals = []
    for seed in (1, 2):
        trials = [l for l in open(os.path.join(sys.argv[2], f"{name}-seed{seed}", "trials.csv")) if not l.startswith("#")]
        header = trials[0].strip().split(",")
        finals.append(float(trials[-1].strip().split(",")[header.index("real_cost")]))
    assert abs(float(r["final_real_cost_median"]) - sum(finals) / 2) < 1e-9 * abs(sum(finals)), (r, finals)
    solved = int(r["solved"])
    assert 0 <= solved <= 2 and float(r["success_low"]) <= solved / 2 <= float(r["success_high"]), r
PY
    run summary "$work/s/runs/pendulum-horizon-10-seed1" "$work/s/runs/pendulum-horizon-10-seed2" --out "$work/two.csv"
    expect_code 0
    grep -q "^pendulum-horizon-10,2,2," "$work/two.csv" || fail "pilco summary of two run folders"
    # Run again: every run is finished, nothing is redone.
    before=$(stat -c %Y "$work/s/runs/pendulum-horizon-15-seed1/policy_002.yaml")
    if [[ $case_name == sweep-parallel ]]; then
      run sweep "$work/sweep.yaml" --out "$work/s" -j 2
      expect_code 0
      grep -q "continuing the sweep" "$err" || fail "the sweep run again does not say it continues"
      [[ $(stat -c %Y "$work/s/runs/pendulum-horizon-15-seed1/policy_002.yaml") == "$before" ]] || fail "a finished run was redone"
      grep -q "continuing the run" "$work/s/logs/pendulum-horizon-15-seed1.err" || fail "the job did not continue its run"
    fi
    # Another sweep into the same folder is refused before anything runs.
    sed 's/\[10, 15\]/[10, 20]/' "$work/sweep.yaml" >"$work/other.yaml"
    run sweep "$work/other.yaml" --out "$work/s" -j 2
    expect_code 2
    grep -q "holds another sweep" "$err" || fail "a second sweep into the folder is not refused"
    [[ ! -e $work/s/runs/pendulum-horizon-20-seed1 ]] || fail "the refused sweep started a job"
    ;;
  sweep-bad)
    # Bad sweep files: a clear error naming the file and field, and nothing is started.
    check_bad_sweep() {  # expected message, then the sweep file's lines
      local expected=$1
      shift
      printf '%s\n' "$@" >"$work/bad.yaml"
      run sweep "$work/bad.yaml" --out "$work/never" --scheduler none
      expect_code 2
      grep -qF -- "$expected" "$err" || fail "'$expected' not in: $(cat "$err")"
      [[ ! -e $work/never ]] || fail "a bad sweep wrote its folder"
    }
    scen="scenarios: [$PWD/configs/pendulum.yaml]"
    check_bad_sweep "bad.yaml:2:1: field 'seed': unknown field (did you mean 'seeds'?); allowed here: name, description, scenarios, seeds," "$scen" "seed: [1]"
    check_bad_sweep "bad.yaml:1:1: field 'seeds': missing required field" "$scen"
    check_bad_sweep "bad.yaml:2:8: field 'seeds': expected a list of at least 1 items" "$scen" "seeds: []"
    check_bad_sweep "field 'seeds': a seed appears twice" "$scen" "seeds: [1, 1]"
    check_bad_sweep "bad.yaml:2:9: field 'seeds[0]': expected a seed (a whole number from 0), got '-1'" "$scen" "seeds: [-1]"
    check_bad_sweep "field 'grid.learning.horizon': expected a non-empty list of values" "$scen" "seeds: [1]" \
      "grid: {learning.horizon: []}"
    check_bad_sweep "--set learning.horizn=10: field 'learning.horizn': unknown field (did you mean 'horizon'?)" \
      "$scen" "seeds: [1]" "grid: {learning.horizn: [10]}"
    check_bad_sweep "--set learning.horizon=0: field 'learning.horizon': expected an integer >= 1" \
      "$scen" "seeds: [1]" "set: {learning.horizon: 0}"
    check_bad_sweep "two jobs are named 'pendulum-seed1'" "scenarios: [$PWD/configs/pendulum.yaml, $PWD/configs/pendulum.yaml]" \
      "seeds: [1]"
    check_bad_sweep "two jobs are named 'pendulum-description-a_b-seed1'" "$scen" "seeds: [1]" \
      "grid: {description: ['a b', 'a?b']}"
    check_bad_sweep "bad.yaml:1:13: field 'scenarios': cannot open '$work/missing.yaml': No such file or directory" \
      "scenarios: [missing.yaml]" "seeds: [1]"
    check_bad_sweep "field 'variants[0].set': expected a map of PATH: VALUE" "$scen" "seeds: [1]" "variants: [{name: a, set: 3}]"
    # --set on the command line: the same checks, recorded in run.yaml; --resume refuses --set.
    run check configs/pendulum.yaml --set learning.horizn=3
    expect_code 2
    grep -q -- "--set learning.horizn=3: field 'learning.horizn': unknown field (did you mean 'horizon'?)" "$err" \
      || fail "an unknown --set path is not explained"
    run check configs/pendulum.yaml --set learning.horizon=abc
    expect_code 2
    grep -q -- "--set learning.horizon=abc: field 'learning.horizon': expected an integer" "$err" || fail "a bad --set value"
    run check configs/pendulum.yaml --set horizon
    expect_code 2
    grep -q -- "--set horizon: expected PATH=VALUE" "$err" || fail "a --set without '='"
    run check configs/pendulum.yaml --set start.mean.1=0.5 --set learning.horizon=12
    expect_code 0
    grep -q "^  mean: \[0, 0.5\]$" "$out" && grep -q "^  horizon: 12$" "$out" || fail "check --set does not print the result"
    ;;
  export-act)
    # pilco act reproduces the controls a run applied; the exported C99 header gives the same
    # numbers; linear policies and squashed RBF policies; bad state input is refused.
    sed -e 's/^  horizon: 40 .*/  horizon: 15/' -e 's/^  iterations: 20/  iterations: 2/' \
      -e 's/^    max_iterations: 75/    max_iterations: 10/' -e '/^    fresh_starts/d' configs/pendulum.yaml >"$work/small.yaml"
    run run "$work/small.yaml" --seed 3 --out "$work/run"
    expect_code 0
    # The trial of policy 2 was driven by u = policy(measured state) at every step.
    run act "$work/small.yaml" --policy "$work/run/policy_002.yaml" --in "$work/run/trial_002.csv"
    expect_code 0
    cp "$out" "$work/act.csv"
    python3 - "$work/run/trial_002.csv" "$work/act.csv" <<'PY' || fail "pilco act does not give the run's controls"
import sys
rows = [l.strip().split(",") for l in open(sys.argv[1]) if not l.startswith("#")]
header, rows = rows[0], rows[1:]
applied = [float(r[header.index("u")]) for r in rows]
acted = [l.strip() for l in open(sys.argv[2])]
assert acted[0] == "u", acted[0]
acted = [float(x) for x in acted[1:]]
assert len(acted) == len(applied), (len(acted), len(applied))
# The last row's action is not applied (the trial ends there); every other must agree.
worst = max(abs(a - b) for a, b in zip(applied[:-1], acted[:-1]))
assert worst <= 1e-12 * 2.5, worst
PY
    # The exported header, compiled as C99 with every warning, gives the same controls.
    run export "$work/small.yaml" --policy "$work/run/policy_002.yaml" --format c --name swing_up --out "$work/swing_up.h"
    expect_code 0
    cat >"$work/main.c" <<'C'
#include <math.h>
#include <stdio.h>
#include "swing_up.h"
int main(void) {
  double state[SWING_UP_STATE_DIM], control[SWING_UP_CONTROL_DIM];
  char header[256];
  if (!fgets(header, sizeof header, stdin)) return 1;
  while (scanf("%lf,%lf", &state[0], &state[1]) == 2) {
    swing_up(state, control);
    /* The size of the terms the control sums, sf^2 sum_i |beta_i| k_i: what the rounding of
       two evaluations (here with the C library's exp, pilco's own in pilco act) scales with. */
    const double input[3] = {state[0], sin(state[1]), cos(state[1])};
    double scale = 0.0;
    for (int i = 0; i < (int)(sizeof swing_up_centres / sizeof swing_up_centres[0]); ++i) {
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        const double z = input[d] - swing_up_centres[i][d];
        r2 += z * z * swing_up_inverse_squared_lengths[0][d];
      }
      scale += fabs(swing_up_beta[0][i]) * exp(-0.5 * r2);
    }
    printf("%.17g,%.17g\n", control[0], scale * swing_up_signal_variance[0]);
  }
  return 0;
}
C
    cc -std=c99 -Wall -Wextra -Wpedantic -Werror -I"$work" "$work/main.c" -lm -o "$work/controller" \
      || fail "the exported header does not compile as C99"
    grep -q 'swing_up_state_names\[SWING_UP_STATE_DIM\] = {"dtheta", "theta"}' "$work/swing_up.h" || fail "the header does not name the states"
    awk -F, '!/^#/ && $1 != "step" { print $3 "," $4 }' "$work/run/trial_002.csv" >"$work/states.csv"
    sed -i '1i dtheta,theta' "$work/states.csv"
    "$work/controller" <"$work/states.csv" >"$work/c.out" || fail "the C controller failed"
    python3 - "$work/act.csv" "$work/c.out" <<'PY' || fail "the C header and pilco act disagree"
import sys
acted = [float(x) for x in open(sys.argv[1]).read().split()[1:]]
rows = [[float(v) for v in l.split(",")] for l in open(sys.argv[2]).read().split()]
assert len(rows) == len(acted), (len(rows), len(acted))
# Within 100 ulp of the sum's terms, times the squashing's largest slope (3/2 u_max).
for a, (c, scale) in zip(acted, rows):
    assert abs(a - c) <= 1.5 * 2.5 * 100 * 2.2e-16 * max(scale, 1.0), (a, c, scale)
PY
    # A linear policy: exactly w x + b, squashed.
    cat >"$work/linear.yaml" <<'YAML'
type: linear
inputs: [dtheta, sin(theta), cos(theta)]
max_control: [2.5]
weights:
  - [0.1, -0.2, 0.05]
bias: [0.1]
YAML
    printf 'theta,dtheta,t\n0.5,1.5,0\n' | "$pilco" act configs/pendulum.yaml --policy "$work/linear.yaml" >"$work/lin.out" 2>"$err" \
      || fail "act of a linear policy failed"
    python3 - "$work/lin.out" <<'PY' || fail "the linear policy's control is not max_u sat(w x + b)"
import math, sys
v = 0.1 * 1.5 - 0.2 * math.sin(0.5) + 0.05 * math.cos(0.5) + 0.1
u = 2.5 * (9 / 8 * math.sin(v) + 1 / 8 * math.sin(3 * v))
got = float(open(sys.argv[1]).read().split()[1])
assert abs(got - u) <= 1e-14, (got, u)
PY
    run export configs/pendulum.yaml --policy "$work/linear.yaml" --name "bad name"
    expect_code 2
    grep -q "'bad name' is not a C identifier" "$err" || fail "a bad C name is not refused"
    # Bad states: a missing column, a field that is not a number, a short row.
    printf 'dtheta,t\n0,0\n' | "$pilco" act configs/pendulum.yaml --policy "$work/linear.yaml" >"$out" 2>"$err"
    code=$?
    expect_code 2
    grep -q "stdin:1: the header has no column 'theta'" "$err" || fail "a missing state column is not named"
    printf 'dtheta,theta\n0,0\n1,abc\n' | "$pilco" act configs/pendulum.yaml --policy "$work/linear.yaml" >"$out" 2>"$err"
    code=$?
    expect_code 2
    grep -q "stdin:3: column 'theta': 'abc' is not a finite number" "$err" || fail "a bad number is not named"
    [[ $(wc -l <"$out") -eq 2 ]] || fail "the good row before the bad one was not answered"
    printf 'dtheta,theta\n0\n' | "$pilco" act configs/pendulum.yaml --policy "$work/linear.yaml" >"$out" 2>"$err"
    code=$?
    expect_code 2
    grep -q "stdin:2: 1 fields, expected 2" "$err" || fail "a short row is not refused"
    ;;
  ode-plant)
    # The pendulum and the cart-pole written as expressions (examples/*_ode.yaml) roll out as
    # the built-in plants do, to 1e-10; expression errors name the file, line and column.
    for pair in "pendulum pendulum_ode" "cartpole cartpole_ode"; do
      read -r builtin written <<<"$pair"
      run rollout "configs/$builtin.yaml" --seed 4 --out "$work/$builtin.csv"
      expect_code 0
      run rollout "examples/$written.yaml" --seed 4 --out "$work/$written.csv"
      expect_code 0
      python3 - "$work/$builtin.csv" "$work/$written.csv" <<'PY' || fail "$written does not roll out as $builtin"
import sys
def table(path):
    rows = [l.strip().split(",") for l in open(path) if not l.startswith("#")]
    return rows[0], [[float(x) for x in r] for r in rows[1:]]
(ha, a), (hb, b) = table(sys.argv[1]), table(sys.argv[2])
assert ha == hb and len(a) == len(b) and len(a) > 10, (ha, hb, len(a), len(b))
worst = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))
print(f"{sys.argv[2]}: largest difference {worst:.3g}")
assert worst <= 1e-10, worst
PY
    done
    # An expression that does not parse: the file, line and column of the character.
    sed 's|      - dtheta$|      - dtheta * (1 +|' examples/pendulum_ode.yaml >"$work/bad1.yaml"
    run check "$work/bad1.yaml"
    expect_code 2
    line=$(grep -n '      - dtheta \* (1 +' "$work/bad1.yaml" | cut -d: -f1)
    grep -q "bad1.yaml:$line:.*field 'plant.parameters.derivatives.1': dtheta/dt: " "$err" \
      || fail "a broken expression is not placed: $(cat "$err")"
    # An unknown name, in a quoted expression: the column of the name in the file.
    sed 's|      - dtheta$|      - "dtheta + omega"|' examples/pendulum_ode.yaml >"$work/bad2.yaml"
    run check "$work/bad2.yaml"
    expect_code 2
    line=$(grep -n 'dtheta + omega' "$work/bad2.yaml" | cut -d: -f1)
    column=$(( $(grep 'dtheta + omega' "$work/bad2.yaml" | awk '{ print index($0, "omega") }') ))
    grep -q "bad2.yaml:$line:$column: field 'plant.parameters.derivatives.1': dtheta/dt: Unexpected token \"omega\"" "$err" \
      || fail "an unknown name is not placed at line $line, column $column: $(cat "$err")"
    # One expression per state; names that clash.
    sed 's|      - dtheta$||' examples/pendulum_ode.yaml >"$work/bad3.yaml"
    run check "$work/bad3.yaml"
    expect_code 2
    grep -q "1 expressions for 2 states" "$err" || fail "a missing expression is not explained: $(cat "$err")"
    sed 's|{name: g, value: 9.82}|{name: theta, value: 9.82}|' examples/pendulum_ode.yaml >"$work/bad4.yaml"
    run check "$work/bad4.yaml"
    expect_code 2
    grep -q "constant 'theta' is used twice" "$err" || fail "a constant named like a state is not refused: $(cat "$err")"
    ;;
  external-system)
    # A system without equations (plant type external): pilco run applies each policy through
    # the system's command, or waits for the trial recorded by hand (exit code 3) and resumes
    # when the file is there. The "robot" here is pilco's own pendulum, driven by a script.
    cat >"$work/robot.sh" <<ROBOT
#!/usr/bin/env bash
# robot.sh POLICY ACTIONS OUT TRIAL HORIZON: apply the policy (or the random actions), record
set -euo pipefail
if [[ -n \$1 ]]; then
  exec "$pilco" rollout "$PWD/configs/pendulum.yaml" --seed "\$4" --horizon "\$5" --policy "\$1" --out "\$3" 2>/dev/null
else
  exec "$pilco" rollout "$PWD/configs/pendulum.yaml" --seed "\$4" --horizon "\$5" --actions "\$2" --out "\$3" 2>/dev/null
fi
ROBOT
    chmod +x "$work/robot.sh"
    python3 - configs/pendulum.yaml "$work" <<'PY'
import re, sys
src = open(sys.argv[1]).read()
plant = """plant:
  type: external
  parameters:
    state_names: [dtheta, theta]
    angles: [theta]
    command: %s/robot.sh {policy} {actions} {out} {trial} {horizon}
  sampling_time: 0.1""" % sys.argv[2]
out = re.sub(r"plant:\n  type: pendulum\n  parameters: \{[^}]*\}\n  sampling_time: 0.1", plant, src)
assert out != src
out = out.replace("  horizon: 40 ", "  horizon: 15 ").replace("  iterations: 20", "  iterations: 2")
out = out.replace("    max_iterations: 75", "    max_iterations: 10")
open(sys.argv[2] + "/robot.yaml", "w").write(out)
open(sys.argv[2] + "/hand.yaml", "w").write("\n".join(l for l in out.split("\n") if "command:" not in l))
PY
    # Through the command: the whole run.
    run run "$work/robot.yaml" --seed 2 --out "$work/r"
    expect_code 0
    [[ $(grep -vc '^#' "$work/r/trials.csv") -eq 4 ]] || fail "the run through the command did not record 3 trials"
    grep -q "actions: recorded on the system" "$work/r/trial_002.csv" || fail "trial 2 is not the recorded one"
    [[ -f $work/r/incoming/actions_000.csv ]] || fail "no actions file for the random trial"
    # The recorded trial is what the system did: its states are the rollout's.
    cmp -s <(grep -v '^#' "$work/r/incoming/trial_001.csv" | cut -d, -f3,4) \
      <(grep -v '^#' "$work/r/trial_001.csv" | cut -d, -f3,4) || fail "the trial file is not the recorded states"
    # By hand: exit code 3 naming what to apply and where to record it; resume when it is there.
    run run "$work/hand.yaml" --seed 2 --out "$work/h"
    expect_code 3
    grep -q "waiting for the system: apply the actions of $work/h/incoming/actions_000.csv on the system for 15 steps of 0.1 s and record trial 0 to $work/h/incoming/trial_000.csv; then \`pilco run --resume $work/h\`" "$err" \
      || fail "the run does not say what to record: $(cat "$err")"
    "$work/robot.sh" "" "$work/h/incoming/actions_000.csv" "$work/h/incoming/trial_000.csv" 0 15
    run run --resume "$work/h"
    expect_code 3
    grep -q "apply $work/h/policy_001.yaml on the system" "$err" || fail "the resumed run does not ask for trial 1"
    # A recording at another sampling time is refused, naming the file and row; nothing is lost.
    sed 's/^1,0.1,/1,0.15,/' "$work/r/incoming/trial_001.csv" >"$work/h/incoming/trial_001.csv"
    run run --resume "$work/h"
    expect_code 2
    grep -q "incoming/trial_001.csv: row 2: time 0.15 is 0.15 s after the row before; the scenario samples every 0.1 s" "$err" \
      || fail "a recording at another sampling time is not refused: $(cat "$err")"
    "$work/robot.sh" "$work/h/policy_001.yaml" "" "$work/h/incoming/trial_001.csv" 1 15
    run run --resume "$work/h"
    expect_code 3
    "$work/robot.sh" "$work/h/policy_002.yaml" "" "$work/h/incoming/trial_002.csv" 2 15
    run run --resume "$work/h"
    expect_code 0
    [[ $(grep -vc '^#' "$work/h/trials.csv") -eq 4 ]] || fail "the run by hand did not finish"
    # A system without equations cannot be simulated.
    run rollout "$work/hand.yaml" --out "$work/x.csv"
    expect_code 2
    grep -q "has an external plant (no equations of motion)" "$err" || fail "rollout of an external system is not refused"
    ;;
  *)
    echo "unknown test case '$case_name'" >&2
    exit 2
    ;;
esac
exit 0
