#!/usr/bin/env bash
# Builds aerie and runs every test of the default suite (tests labelled `long` are
# left out; run them with: ctest --test-dir build -L long).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/build.sh
ctest --test-dir build -LE long -j "${AERIE_JOBS:-$(nproc)}" --output-on-failure --timeout 600
