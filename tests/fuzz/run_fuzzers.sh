#!/usr/bin/env bash
# Builds (if needed) and runs the libFuzzer harnesses of the file readers, one after another.
#
#   tests/fuzz/run_fuzzers.sh [SECONDS] [READER...]
#
# SECONDS per reader (default 600); READER: scenario, model_file, policy_file, trajectory_file
# (default: all four). Needs clang and libFuzzer (Debian: clang, libclang-rt-14-dev).
#
# Build: build/fuzz (tests/fuzz/CMakeLists.txt, a project of its own), configured on first use
# and brought up to date every time (nice -n 5, PILCO_FUZZ_JOBS parallel jobs, default 2).
# Corpus: tests/fuzz/corpus/<reader>/ are the seeds (never written); the inputs the fuzzer adds
# go to build/fuzz/corpus/<reader>/ and are reused by the next run. Crashes, timeouts (-timeout=5:
# a hang), out-of-memory (-rss_limit_mb=2048) and leaks go to build/fuzz/artifacts/<reader>/,
# the full log to build/fuzz/logs/<reader>.log. Reproduce one with
#   build/fuzz/fuzz_<reader> build/fuzz/artifacts/<reader>/crash-...
#
# Prints per reader: executions, executions per second, coverage (cov: edges, ft: features),
# corpus size and any crash/timeout/oom found. Exits 1 when anything was found (or a fuzzer
# failed without leaving an artifact), 2 when the build failed.
#
# Environment: PILCO_FUZZ_STRICT=1 makes exceptions that are not pilco::Error findings,
# PILCO_FUZZ_ROUNDTRIP=1 adds the writers' round trip (see tests/fuzz/fuzz_common.hpp);
# PILCO_FUZZ_FLAGS adds libFuzzer flags (e.g. "-jobs=2 -workers=2").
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
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export PILCO_THREADS=${PILCO_THREADS:-1}

# The last value of "key: value" in libFuzzer's status lines, or a final-stats figure.
last_field() { grep -o "$1: [^ ]*" "$2" | tail -1 | cut -d' ' -f2; }
final_stat() { grep -o "^stat::$1: *[0-9]*" "$2" | tail -1 | awk '{print $2}'; }

summary=()
found_any=0
for r in "${readers[@]}"; do
  corpus=$build/corpus/$r
  artifacts=$build/artifacts/$r
  log=$build/logs/$r.log
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  stamp=$(mktemp)
  echo "== fuzz_$r: $duration s, -max_len=$(max_len_of "$r"), log $log"
  # shellcheck disable=SC2086  # PILCO_FUZZ_FLAGS is a list of flags
  nice -n 5 "$build/fuzz_$r" -max_total_time="$duration" -max_len="$(max_len_of "$r")" -timeout=5 \
    -rss_limit_mb=2048 -dict="$(dict_of "$r")" -artifact_prefix="$artifacts/" -print_final_stats=1 \
    ${PILCO_FUZZ_FLAGS:-} "$corpus" "$src/corpus/$r" >"$log" 2>&1
  rc=$?

  execs=$(final_stat number_of_executed_units "$log")
  rate=$(final_stat average_exec_per_sec "$log")
  cov=$(last_field cov "$log")
  ft=$(last_field ft "$log")
  corp=$(last_field corp "$log")
  mapfile -t new < <(find "$artifacts" -type f -newer "$stamp" \
    \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) | sort)
  rm -f "$stamp"
  kinds=""
  for f in "${new[@]}"; do kinds+=" $(basename "$f" | cut -d- -f1)"; done
  if ((${#new[@]} > 0)); then
    result="FOUND:$kinds (${new[*]})"
    found_any=1
    grep -m1 -E "^==[0-9]+==ERROR|runtime error|^==[0-9]+== ERROR: libFuzzer|SUMMARY:" "$log" | sed 's/^/   /'
  elif ((rc != 0)); then
    result="FAILED: fuzzer exit code $rc without an artifact (see the log)"
    found_any=1
  else
    result="nothing found"
  fi
  foreign=$(grep -c "^\[pilco-fuzz\] a reader threw" "$log")
  ((foreign > 0)) && result+="; $foreign non-pilco exception type(s), see the log"
  line=$(printf '%-16s execs %10s  execs/s %7s  cov %6s  ft %7s  corpus %-12s %s' "$r" "${execs:-?}" \
    "${rate:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "$result")
  echo "$line"
  summary+=("$line")
done

echo
echo "== summary ($duration s per reader; corpus: units/bytes in the fuzzer's corpus at the end)"
printf '%s\n' "${summary[@]}"
exit "$found_any"
