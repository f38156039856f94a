#!/usr/bin/env bash
# Runs every libFuzzer target of fuzz/ (fuzz/fuzz_targets.hpp) for SECONDS
# each (default 600), two at a time (AERIE_JOBS), under ASan and UBSan.
#
#   scripts/fuzz.sh [SECONDS] [TARGET ...]
#
# Builds build-fuzz/ with clang. Each target starts from its corpus in
# fuzz/corpus/<target>/ and, where it reads a configuration format, the
# shipped files of config/. What it finds is in build-fuzz/artifacts/<target>/
# (crash-*, leak-*, timeout-*, oom-*); a finding fails the script. Inputs that
# reach new code are merged back into fuzz/corpus/<target>/ (commit them);
# tests/fuzz_replay_test replays that corpus and fuzz/regressions/ in every
# test run. A per-target summary ends the output; the logs are in
# build-fuzz/logs/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
all=(mission plan vehicle scenario camera bundle fault_matrix overrides inertialnav image station_request
     capture_png mavlink camera_channel autopilot_link campaign recording)
seconds="${1:-600}"
[[ $# -gt 0 ]] && shift
targets=("$@")
((${#targets[@]} == 0)) && targets=("${all[@]}")
if [[ ! "$seconds" =~ ^[0-9]+$ ]] || ((seconds < 1)); then
  echo "fuzz.sh: SECONDS: expected a whole number of seconds >= 1, got '$seconds'" >&2
  exit 2
fi
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (expected one of: ${all[*]})" >&2; exit 2; }
done

bash scripts/ensure-packages.sh fuzz
jobs="${AERIE_JOBS:-$(nproc)}"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DAERIE_FUZZ=ON \
  -DAERIE_BUILD_TESTS=OFF -DAERIE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-fuzz -j "$jobs" --target "${targets[@]/#/fuzz_}"

# The shipped files a target starts from, besides its own corpus.
seeds_of() {
  case "$1" in
    mission | plan) echo config/missions ;;
    vehicle) echo config/vehicles ;;
    scenario) echo config/scenarios ;;
    camera) echo config/cameras ;;
    bundle) echo config/bundles ;;
    fault_matrix) echo config ;;
    campaign) echo config/campaigns ;;
    *) ;;
  esac
}
max_len_of() {
  case "$1" in
    image | capture_png | plan | recording) echo 262144 ;;
    inertialnav) echo 65536 ;;
    mavlink | autopilot_link) echo 4096 ;;
    camera_channel) echo 65536 ;;
    *) echo 32768 ;;
  esac
}

fuzz_one() {
  local t="$1" work="build-fuzz/corpus/$1" art="build-fuzz/artifacts/$1/"
  mkdir -p "$work" "$art" "fuzz/corpus/$t" build-fuzz/logs
  rm -f "$art"*
  # halt on the first report; a leak is a finding too.
  ASAN_OPTIONS="detect_leaks=1:halt_on_error=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
    "build-fuzz/fuzz/fuzz_$t" "$work" "fuzz/corpus/$t" $(seeds_of "$t") \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len_of "$t")" \
    -artifact_prefix="$art" -print_final_stats=1 >"build-fuzz/logs/$t.log" 2>&1 || true
  # Keep what reached new code, minimised against what the repository has.
  "build-fuzz/fuzz/fuzz_$t" -merge=1 "fuzz/corpus/$t" "$work" >"build-fuzz/logs/$t.merge.log" 2>&1 || true
}
export -f fuzz_one seeds_of max_len_of
export seconds

printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'fuzz_one {}'

status=0
printf '%-13s %8s %12s %6s %8s %7s %9s  %s\n' target seconds runs cov corpus rss_mb slowest_s findings
for t in "${targets[@]}"; do
  log="build-fuzz/logs/$t.log"
  stat() { sed -nE "s/^stat::$1: *([0-9]+).*/\1/p" "$log" | tail -1; }
  cov="$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)"
  findings="$(find "build-fuzz/artifacts/$t" -type f | sed 's|.*/||' | tr '\n' ' ')"
  [[ -n "$findings" ]] && status=1
  printf '%-13s %8s %12s %6s %8s %7s %9s  %s\n' "$t" "$seconds" "$(stat number_of_executed_units)" \
    "${cov:-?}" "$(find "fuzz/corpus/$t" -type f | wc -l)" "$(stat peak_rss_mb)" \
    "$(stat slowest_unit_time_sec)" "${findings:-none}"
done
exit "$status"
