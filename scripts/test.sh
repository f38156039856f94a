#!/usr/bin/env bash
# Builds aerie and runs every test of the default suite (tests labelled `long` are
# left out; run them with: ctest --test-dir build -L long).
#
#   scripts/test.sh             Release build in build/, the default suite
#   scripts/test.sh --sanitize  the same suite built with AddressSanitizer and
#                               UndefinedBehaviorSanitizer in build-sanitize/;
#                               any report fails the test that caused it
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
case "${1:-}" in
  "") bash scripts/build.sh
      tree=build ;;
  --sanitize)
      bash scripts/ensure-packages.sh
      cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DAERIE_SANITIZE=ON \
            -DAERIE_BUILD_BENCHMARKS=OFF >/dev/null
      cmake --build build-sanitize -j "${AERIE_JOBS:-$(nproc)}"
      # halt_on_error: the first report ends the program with a failure;
      # detect_leaks: a leak fails the test too.
      export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:exitcode=86"
      export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87"
      tree=build-sanitize ;;
  *) echo "test.sh: unknown option '$1' (expected nothing or --sanitize)" >&2; exit 2 ;;
esac
ctest --test-dir "$tree" -LE long -j "${AERIE_JOBS:-$(nproc)}" --output-on-failure --timeout 600
