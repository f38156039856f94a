#!/usr/bin/env bash
# The main job: builds aerie, then plans and checks the default field-survey mission.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/build.sh
mkdir -p out
build/bin/aerie mission check config/missions/field-survey.yaml
build/bin/aerie mission plan config/missions/field-survey.yaml --out out/field-survey.csv
echo "trajectory written to out/field-survey.csv"
