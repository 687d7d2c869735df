#!/usr/bin/env bash
# Builds (if needed) and runs the libFuzzer harnesses of the file readers, one after another.
#
#   tests/fuzz/run_fuzzers.sh [SECONDS] [READER...]
#
# SECONDS per reader (default 600); READER: scenario, model_file, policy_file, trajectory_file
# (default: all four). Needs clang and libFuzzer (Debian: clang, libclang-rt-14-dev), which
# `.ci/install-deps --fuzz` installs with the rest.
#
# Build: build/fuzz (tests/fuzz/CMakeLists.txt, a project of its own), configured on first use
# and brought up to date every time (nice -n 5, PILCO_FUZZ_JOBS parallel jobs, default 2).
# Corpus: tests/fuzz/corpus/<reader>/ are the seeds (never written); the inputs the fuzzer adds
# go to build/fuzz/corpus/<reader>/ and are reused by the next run. Crashes, timeouts (-timeout=5:
# a hang), out-of-memory (-rss_limit_mb=2048) and leaks go to build/fuzz/artifacts/<reader>/,
# each with the stack trace of a run of it in <artifact>.txt; the log is
# build/fuzz/logs/<reader>.log. The fuzzer runs in fork mode (-fork=1 -ignore_crashes=1
# -ignore_timeouts=1 -ignore_ooms=1), so it keeps going after a finding and collects them all;
# PILCO_FUZZ_FORK=0 runs it in one process, which stops at the first. Reproduce one with
#   build/fuzz/fuzz_<reader> build/fuzz/artifacts/<reader>/crash-...
#
# Prints per reader: executions, executions per second, coverage (cov and ft as libFuzzer's last
# status line gives them; fork mode counts cov differently from a single process),
# corpus size and any crash/timeout/oom found. Exits 1 when anything was found (or a fuzzer
# failed without leaving an artifact), 2 when the build failed.
#
# The harnesses' notes (exceptions that are not pilco::Error, skipped inputs) are collected in
# build/fuzz/logs/<reader>.notes and listed.
#
# Environment (see tests/fuzz/fuzz_common.hpp): PILCO_FUZZ_STRICT=1 makes exceptions that are
# not pilco::Error findings; PILCO_FUZZ_ROUNDTRIP=1 adds the writers' round trip;
# PILCO_FUZZ_SKIP_KNOWN=1 skips the inputs that hit yaml-cpp 0.7's known LoadAll loop
# (jbeder/yaml-cpp#1040: a stream starting with ','; the readers avoid it since b4249cd); PILCO_FUZZ_WATCHDOG_SECONDS (default 20)
# ends an input that libFuzzer's -timeout failed to end (its handler can deadlock in malloc);
# PILCO_FUZZ_FLAGS adds libFuzzer flags.
set -u -o pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
duration=${1:-600}
[[ $# -gt 0 ]] && shift
if ! [[ $duration =~ ^[0-9]+$ ]] || ((duration < 1)); then
  echo "usage: $0 [SECONDS] [scenario|model_file|policy_file|trajectory_file ...]" >&2
  exit 2
fi
readers=("$@")
((${#readers[@]} == 0)) && readers=(scenario model_file policy_file trajectory_file)

build=$root/build/fuzz
src=$root/tests/fuzz
jobs=${PILCO_FUZZ_JOBS:-2}

# Per format: the longest input (the largest seeds are about 9 KB, 2.7 KB, 1.7 KB and 3.7 KB)
# and the dictionary.
max_len_of() {
  case $1 in
    scenario) echo 8192 ;;
    model_file) echo 16384 ;;
    policy_file) echo 4096 ;;
    trajectory_file) echo 8192 ;;
    *) return 1 ;;
  esac
}
dict_of() {
  case $1 in
    trajectory_file) echo "$src/csv.dict" ;;
    *) echo "$src/yaml.dict" ;;
  esac
}
for r in "${readers[@]}"; do
  max_len_of "$r" >/dev/null || { echo "unknown reader '$r'" >&2; exit 2; }
done

if [[ ! -f $build/build.ninja ]]; then
  nice -n 5 cmake -S "$src" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="${PILCO_FUZZ_CXX:-clang++}" \
    -DCMAKE_BUILD_TYPE=Fuzz || exit 2
fi
targets=()
for r in "${readers[@]}"; do targets+=("fuzz_$r"); done
nice -n 5 cmake --build "$build" -j "$jobs" --target "${targets[@]}" || exit 2

export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export PILCO_THREADS=${PILCO_THREADS:-1}

fork=${PILCO_FUZZ_FORK:-1}
if [[ $fork == 1 ]]; then
  # One child process at a time that is restarted after a crash, timeout or oom, so the run
  # lasts SECONDS and collects every finding rather than stopping at the first.
  mode=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
else
  mode=()
fi

# A finding's top frame (outside the sanitizer and libFuzzer runtimes) and its first three frames
# in lib/pilco, from the stack trace in file $1.
frames() {
  local shorten='s/^ +(#[0-9]+) 0x[0-9a-f]+ (in )?/\1 /; s/\(anonymous namespace\)/{anon}/g; s/([A-Za-z0-9_>]\]?)\(.*\) ([/(])/\1(...) \2/; s/ \(BuildId: [0-9a-f]*\)//'
  grep -E "^ +#[0-9]+ " "$1" | grep -vE "__sanitizer|fuzzer::|__asan|sysdeps/|__interceptor|__ubsan|libc\.so|pthread_kill|operator new|operator delete|[^a-z_]malloc|[^a-z_]free|abort|raise" \
    | head -1 | sed -E "$shorten"
  grep -E "^ +#[0-9]+ .* in .*/lib/pilco/" "$1" | head -3 | sed -E "$shorten"
}
# The last value of a libFuzzer final-stats figure (one-process mode).
final_stat() { grep -o "^stat::$1: *[0-9]*" "$2" | tail -1 | awk '{print $2}'; }

summary=()
found_any=0
for r in "${readers[@]}"; do
  corpus=$build/corpus/$r
  artifacts=$build/artifacts/$r
  log=$build/logs/$r.log
  notes=$build/logs/$r.notes
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  rm -f "$notes"
  export PILCO_FUZZ_ARTIFACT_PREFIX=$artifacts/ PILCO_FUZZ_NOTES=$notes
  stamp=$(mktemp)
  echo "== fuzz_$r: $duration s, -max_len=$(max_len_of "$r"), log $log"
  # shellcheck disable=SC2086  # PILCO_FUZZ_FLAGS is a list of flags
  # timeout: a last resort should a stuck inner process hold the run up.
  timeout -k 30 $((duration + 300)) nice -n 5 "$build/fuzz_$r" "${mode[@]}" -max_total_time="$duration" -max_len="$(max_len_of "$r")" \
    -timeout=5 -rss_limit_mb=2048 -dict="$(dict_of "$r")" -artifact_prefix="$artifacts/" \
    -print_final_stats=1 -print_funcs=0 ${PILCO_FUZZ_FLAGS:-} "$corpus" "$src/corpus/$r" >"$log" 2>&1
  rc=$?

  # Status lines: "#N  NEW  cov: C ft: F corp: U/B exec/s: E ..." (one process) or
  # "#N: cov: C ft: F corp: U exec/s E oom/timeout/crash: a/b/c time: Ts ..." (fork mode).
  status=$(grep -E "^#[0-9]+:?[[:space:]].*cov: " "$log" | tail -1)
  execs=$(final_stat number_of_executed_units "$log")
  rate=$(final_stat average_exec_per_sec "$log")
  if [[ -z $execs ]]; then
    execs=$(sed -E 's/^#([0-9]+).*/\1/' <<<"$status")
    secs=$(grep -o "time: [0-9]*s" <<<"$status" | grep -o "[0-9]*")
    [[ -n $execs && -n $secs && $secs -gt 0 ]] && rate=$((execs / secs))
  fi
  cov=$(grep -o "cov: [0-9]*" <<<"$status" | cut -d' ' -f2)
  ft=$(grep -o "ft: [0-9]*" <<<"$status" | cut -d' ' -f2)
  corp=$(grep -o "corp: [^ ]*" <<<"$status" | cut -d' ' -f2)
  mapfile -t new < <(find "$artifacts" -type f -newer "$stamp" \
    \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) | sort)
  rm -f "$stamp"

  declare -A kinds=()
  for f in "${new[@]}"; do
    kind=$(basename "$f" | cut -d- -f1)
    kinds[$kind]=$((${kinds[$kind]:-0} + 1))
    # The stack trace next to the reproducer, as a single run of it gives it.
    PILCO_FUZZ_NOTES= timeout -k 10 120 nice -n 5 "$build/fuzz_$r" -timeout=5 -rss_limit_mb=2048 "$f" >"$f.txt" 2>&1
    echo "   $kind: $f"
    frames "$f.txt" | awk '!seen[$0]++' | sed 's/^/      /'
  done
  if ((${#new[@]} > 0)); then
    result="FOUND:"
    for k in "${!kinds[@]}"; do result+=" ${kinds[$k]} $k"; done
    found_any=1
  elif ((rc != 0)); then
    result="FAILED: fuzzer exit code $rc without an artifact (see the log)"
    found_any=1
  else
    result="nothing found"
  fi
  unset kinds
  if [[ -s $notes ]]; then
    sort -u -o "$notes" "$notes"
    sed 's/^/   note: /' "$notes" | cut -c1-300
    foreign=$(grep -c "^a reader threw" "$notes")
    ((foreign > 0)) && result+="; $foreign non-pilco exception type(s) (see $notes)"
  fi
  line=$(printf '%-16s execs %9s  execs/s %6s  cov %5s  ft %6s  corpus %-10s %s' "$r" "${execs:-?}" \
    "${rate:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "$result")
  echo "$line"
  summary+=("$line")
done

echo
echo "== summary ($duration s per reader; cov/ft/corpus: libFuzzer's last status line; artifacts and"
echo "   their stack traces (.txt) under $build/artifacts/<reader>/)"
printf '%s\n' "${summary[@]}"
exit "$found_any"
