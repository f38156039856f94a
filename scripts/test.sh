#!/usr/bin/env bash
# Builds aerie and runs the tests. Tests labelled `long` are never run here
# (run them with: ctest --test-dir build -L long).
#
#   scripts/test.sh             the README's test command, and what CI runs:
#                               1. Release build in build/ (everything, the
#                                  benchmarks too) and the whole default suite;
#                               2. the sanitizer pass: build-sanitize/ built
#                                  with AddressSanitizer and
#                                  UndefinedBehaviorSanitizer, and the default
#                                  suite there less the closed-loop studies
#                                  (`studies` below) and the browser test
#   scripts/test.sh --release   step 1 only
#   scripts/test.sh --sanitize  the whole default suite sanitized, the studies
#                               included (about 50 minutes on two cores)
#
# Under the sanitizers any report (an address error, undefined behaviour, a
# leak) ends the program that made it, so its test fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="${AERIE_JOBS:-$(nproc)}"

# The closed-loop studies: the seed sweep, the fault matrix's cells and the
# closed-loop tests that take 15 s or more in Release. Sanitized they take
# about 35 of the 50 minutes of the whole suite there, and with them the
# README's command would need about 85 of CI's 90 minutes
# (docs/reliability.md, sanitizers): the README's command flies them in
# Release only; `--sanitize` flies them sanitized too. The console's browser
# test, which drives the page (the station's C++ runs sanitized in the other
# station tests), also runs in Release only here. So do the companion's
# whole flights beside the autopilot fixture (PX4's rules and ArduCopter's):
# two programs paced against the wall clock, which instrumented code (about
# 9 times slower) cannot keep up with; their takeoffs and missions run
# sanitized in the failsafe tests.
studies='^(seed_sweep\.|fault_matrix_test\.Cells/'
studies+='|sim_cli_test\.SimCli\.(TheSeedsThatWereGroundedFlyTheirWholeDuration|APackShortOfChargeIsChargedBeforeTheFirstTakeoff)$'
studies+='|sim_outputs_test\.SimOutputs\.(AKilledRunResumesFromItsCheckpointToItsEnd|SigkillAtAnyMomentLeavesValidFilesAndAReadableStorage|AFinishedRunIsExtendedByALongerDuration)$'
studies+='|vision_sitl_test\.VisionSitl\.(DetectionRangeOfEveryTagSizeOfThePapersStudy|PoseNeverFlipsOver1000NoisyFrontoParallelFrames)$'
studies+='|vehicle_cli_test\.VehicleCli\.(AFlightBesideTheAutopilotLandsOnThePad|AFlightBesideArduPilotLandsOnThePad)$)'

# The test-only npm packages (tests/package.json, pinned by
# tests/package-lock.json) in tests/node_modules: playwright-core for the
# console's browser test, node-mavlink for the MAVLink wire test.
npm_test_tools() {
  command -v npm >/dev/null || bash scripts/ensure-packages.sh npm
  npm ci --prefix tests --no-audit --no-fund --loglevel=error
}

release() {
  bash scripts/build.sh
  npm_test_tools
  ctest --test-dir build -LE long -j "$jobs" --output-on-failure --timeout 600
}

# sanitized [CTEST ARGS...]: builds build-sanitize/ (GCC, -O3 as in Release,
# so that its tests compute the same numbers) and runs the default suite
# there, narrowed by the arguments.
sanitized() {
  bash scripts/ensure-packages.sh
  [[ -d tests/node_modules/playwright-core && -d tests/node_modules/node-mavlink ]] || npm_test_tools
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
      sanitized -E "${studies}|^console_browser_test\$" ;;
  --release) release ;;
  --sanitize) sanitized ;;
  *) echo "test.sh: unknown option '$1' (expected nothing, --release or --sanitize)" >&2; exit 2 ;;
esac
