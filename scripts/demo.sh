#!/usr/bin/env bash
# The main job: builds aerie and runs the whole autonomous system in SITL for
# the paper's 4 h outdoor experiment (config/scenarios/outdoor-4h.yaml): take
# off from the charging pad, fly the mission, find the pad with the camera,
# land, recharge, again and again. A progress line while it runs, the summary
# at the end; summary.json, flights.csv and events.csv in build/outdoor-4h/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/build.sh
build/bin/aerie sim --out build/outdoor-4h
