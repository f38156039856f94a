#!/usr/bin/env bash
# Installs missing packages, configures build/ (Release, Ninja) and builds everything.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/ensure-packages.sh
jobs="${AERIE_JOBS:-$(nproc)}"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${AERIE_BUILD_TYPE:-Release}" >/dev/null
cmake --build build -j "$jobs"
