#!/usr/bin/env bash
# Builds aerie and runs the tests. Tests labelled `long` are never run here
# (run them with: ctest --test-dir build -L long).
#
#   scripts/test.sh             the README's test command, and what CI runs:
#                               1. Release build in build/, the whole default suite;
#                               2. the sanitizer pass: build-sanitize/ built with
#                                  AddressSanitizer and UndefinedBehaviorSanitizer,
#                                  and the default suite there, less the heaviest
#                                  closed-loop tests (`heavy` below)
#   scripts/test.sh --release   step 1 only
#   scripts/test.sh --sanitize  the whole default suite in build-sanitize/,
#                               the heavy tests included (its tests about 40 minutes
#                               on two cores)
#
# Under the sanitizers any report (an address error, undefined behaviour, a
# leak) ends the program that made it, so its test fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="${AERIE_JOBS:-$(nproc)}"

# Left out of the sanitizer pass of the README's command: the closed-loop
# studies (the seed sweep and the fault matrix's cells: many full flights of
# the same code over seeds and cells) and the seven closed-loop tests that
# take 15 s or more in Release. Instrumented, the simulator runs 6 to 8 times
# slower, and these alone take about 33 minutes on two cores: with them the
# whole command would need about 65 of CI's 90 minutes (docs/reliability.md). The other SITL tests fly, sanitized, takeoffs, missions, vision
# landings, charging, restarts and some injected faults; the fault kinds that
# only the matrix injects are not flown sanitized there. `--sanitize` runs
# everything.
heavy='^(seed_sweep\.|fault_matrix_test\.Cells/'
heavy+='|sim_cli_test\.SimCli\.(TheSeedsThatWereGroundedFlyTheirWholeDuration|APackShortOfChargeIsChargedBeforeTheFirstTakeoff)$'
heavy+='|sim_outputs_test\.SimOutputs\.(AKilledRunResumesFromItsCheckpointToItsEnd|SigkillAtAnyMomentLeavesValidFilesAndAReadableStorage|AFinishedRunIsExtendedByALongerDuration)$'
heavy+='|vision_sitl_test\.VisionSitl\.(DetectionRangeOfEveryTagSizeOfThePapersStudy|PoseNeverFlipsOver1000NoisyFrontoParallelFrames)$'
# The browser test drives the page, not the C++ code: it runs in Release.
heavy+='|console_browser_test$)'

# The console's browser test needs playwright-core (tests/package.json,
# pinned by tests/package-lock.json) in tests/node_modules.
browser_test_tools() {
  command -v npm >/dev/null || bash scripts/ensure-packages.sh npm
  npm ci --prefix tests --no-audit --no-fund --loglevel=error
}

release() {
  bash scripts/build.sh
  browser_test_tools
  ctest --test-dir build -LE long -j "$jobs" --output-on-failure --timeout 600
}

# sanitized [CTEST ARGS...]: builds build-sanitize/ and runs the default suite
# there, narrowed by the arguments.
sanitized() {
  bash scripts/ensure-packages.sh
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DAERIE_SANITIZE=ON \
        -DAERIE_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-sanitize -j "$jobs"
  # halt_on_error: the first report ends the program with a failure;
  # detect_leaks: a leak fails the test too.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:exitcode=86"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87"
  ctest --test-dir build-sanitize -LE long -j "$jobs" --output-on-failure --timeout 1800 "$@"
}

case "${1:-}" in
  "") release
      sanitized -E "$heavy" ;;
  --release) release ;;
  --sanitize) sanitized ;;
  *) echo "test.sh: unknown option '$1' (expected nothing, --release or --sanitize)" >&2; exit 2 ;;
esac
