#!/usr/bin/env bash
# The main job: builds aerie, checks the two-minute survey mission and flies
# it in SITL, in still air and in a 30 km/h turbulent wind.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/build.sh
mission=config/missions/survey-2min.yaml
build/bin/aerie mission check "$mission"
build/bin/aerie fly "$mission"
build/bin/aerie fly "$mission" --set wind.mean_kmh=30 --set wind.turbulence=1
