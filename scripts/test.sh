#!/usr/bin/env bash
# Builds aerie and runs the tests. Tests labelled `long` are never run here
# (run them with: ctest --test-dir build -L long).
#
#   scripts/test.sh             the README's test command, and what CI runs:
#                               1. Release build in build/, the whole default suite;
#                               2. the sanitizer pass: build-sanitize/ built with
#                                  AddressSanitizer and UndefinedBehaviorSanitizer,
#                                  and the whole default suite again there (its
#                                  tests about 40 minutes on two cores)
#   scripts/test.sh --release   step 1 only
#   scripts/test.sh --sanitize  step 2 only
#
# Under the sanitizers any report (an address error, undefined behaviour, a
# leak) ends the program that made it, so its test fails.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
jobs="${AERIE_JOBS:-$(nproc)}"

release() {
  bash scripts/build.sh
  ctest --test-dir build -LE long -j "$jobs" --output-on-failure --timeout 600
}

# sanitized: builds build-sanitize/ and runs the default suite there.
sanitized() {
  bash scripts/ensure-packages.sh
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DAERIE_SANITIZE=ON \
        -DAERIE_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-sanitize -j "$jobs"
  # halt_on_error: the first report ends the program with a failure;
  # detect_leaks: a leak fails the test too.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:exitcode=86"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87"
  ctest --test-dir build-sanitize -LE long -j "$jobs" --output-on-failure --timeout 1800
}

case "${1:-}" in
  "") release
      sanitized ;;
  --release) release ;;
  --sanitize) sanitized ;;
  *) echo "test.sh: unknown option '$1' (expected nothing, --release or --sanitize)" >&2; exit 2 ;;
esac
