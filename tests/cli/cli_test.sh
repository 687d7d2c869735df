#!/usr/bin/env bash
# Command-line tests of the pilco program: exit codes and messages on good and bad input.
# Usage: cli_test.sh PILCO CASE [ARG]   (one CASE per ctest entry, see tests/CMakeLists.txt)
set -uo pipefail

pilco=$1
case_name=$2
arg=${3:-}

planned=(check list schema rollout train learn evaluate run)
out=$(mktemp)
err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT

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

expect_code() {
  [[ $code -eq $1 ]] || fail "expected exit code $1, got $code"
}

case $case_name in
  help)
    run --help
    expect_code 0
    for name in "${planned[@]}"; do
      grep -Eq "^ +$name +.*\(not available yet\)$" "$out" \
        || fail "'$name' is not listed as '(not available yet)' in --help"
    done
    grep -Eq "^ +check-gradients +[A-Z]" "$out" || fail "'check-gradients' is not listed in --help"
    if grep -E "^ +check-gradients " "$out" | grep -q "not available"; then
      fail "check-gradients is marked as not available"
    fi
    ;;
  unavailable)
    # With and without a scenario argument where the subcommand takes one.
    args=("$arg")
    case $arg in list | schema) ;; *) args+=(configs/cartpole.yaml) ;; esac
    run "${args[@]}"
    expect_code 3
    [[ -s $out ]] && fail "a subcommand that is not available wrote to stdout"
    grep -Eq "^pilco $arg: not available in this version; it arrives with (scenario files|GP training|policy learning)$" "$err" \
      || fail "missing or wrong 'not available' message"
    run "$arg"
    expect_code 3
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
  *)
    echo "unknown test case '$case_name'" >&2
    exit 2
    ;;
esac
exit 0
