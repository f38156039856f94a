#!/usr/bin/env bash
# Seed sweep: the outdoor scenario flown over many seeds, each in its own wind
# (mean drawn from 0-30 km/h by the seed, direction too), and every flight
# checked:
#   - no crash, no grounding, no emergency landing (nothing is injected);
#   - every landing on the pad, or reported off it (outcome off_pad);
#   - the estimator's health flags clear at every takeoff.
# Prints a line per seed and the totals; exits 1 if any check fails.
#
#   scripts/seed-sweep.sh [--seeds A:B] [--duration D] [--jobs N] [--out DIR]
#                         [--scenario FILE] [--aerie BIN]
#
# Defaults: seeds 1:200, 2h each, jobs = cores, out build/seed-sweep, the
# outdoor-4h scenario, build/bin/aerie. The default test suite runs
# --seeds 1:20 --duration 30m; the long test the defaults.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

seeds="1:200"
duration="2h"
jobs="$(nproc)"
out="$root/build/seed-sweep"
scenario="$root/config/scenarios/outdoor-4h.yaml"
aerie="$root/build/bin/aerie"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seeds) seeds="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --aerie) aerie="$2"; shift 2 ;;
    *) echo "seed-sweep: unknown option '$1' (see the comment at the top of $0)" >&2; exit 2 ;;
  esac
done
if [[ ! "$seeds" =~ ^([0-9]+):([0-9]+)$ ]] || (( BASH_REMATCH[1] > BASH_REMATCH[2] )); then
  echo "seed-sweep: --seeds: expected A:B with A <= B, got '$seeds'" >&2
  exit 2
fi
first="${BASH_REMATCH[1]}" last="${BASH_REMATCH[2]}"
if [[ ! -x "$aerie" ]]; then
  echo "seed-sweep: $aerie not found; build first (bash scripts/build.sh)" >&2
  exit 2
fi
mkdir -p "$out"

# The seed's weather, from a hash of the seed (Knuth's multiplicative hash):
# mean 0-30 km/h in steps of 0.01, direction 0-359 degrees.
wind_of() {
  local h=$(( ($1 * 2654435761) % 4294967296 ))
  printf '%d.%02d %d' $(( (h % 3001) / 100 )) $(( (h % 3001) % 100 )) $(( (h / 3001) % 360 ))
}

fly_seed() {
  local seed="$1" dir="$out/seed-$1"
  read -r kmh deg <<<"$(wind_of "$seed")"
  rm -rf "$dir"
  if ! "$aerie" sim "$scenario" --seed "$seed" --duration "$duration" \
      --set "wind.mean_kmh=$kmh" --set "wind.direction_deg=$deg" \
      --out "$dir" --json >"$dir.json" 2>"$dir.err"; then
    echo "seed $seed: aerie sim failed: $(head -c 300 "$dir.err")" >"$dir.verdict"
    return 0
  fi
  # summary.json (one line on stdout) and flights.csv decide.
  awk -v seed="$seed" -v kmh="$kmh" -F, '
    FNR == 1 && FILENAME ~ /json$/ {
      crashes = $0; sub(/.*"crashes":/, "", crashes); sub(/[,}].*/, "", crashes)
      state = $0; sub(/.*"final_state":"/, "", state); sub(/".*/, "", state)
      next
    }
    FNR == 1 { next }
    {
      n++
      if ($4 == "pad") on++
      else if ($4 == "off_pad") off++
      else bad = bad sprintf(" flight %s %s;", $1, $4)
      if ($13 != "") bad = bad sprintf(" flight %s took off with %s;", $1, $13)
      if ($7 > worst) worst = $7
    }
    END {
      if (crashes != "0") bad = bad " crashed;"
      if (state == "grounded") bad = bad " grounded;"
      if (n == 0) bad = bad " no flight;"
      printf "seed %s: wind %5s km/h, %3d flights, %3d on the pad, %d off it, worst %.3f m%s\n",
             seed, kmh, n, on, off, worst, bad == "" ? "" : " FAIL:" bad
    }' "$dir.json" "$dir/flights.csv" >"$dir.verdict"
}
export -f fly_seed wind_of
export out duration scenario aerie

seq "$first" "$last" | xargs -P "$jobs" -I{} bash -c 'fly_seed {}'

status=0
total=0 pad=0 off=0 failed=0
for seed in $(seq "$first" "$last"); do
  line="$(cat "$out/seed-$seed.verdict")"
  echo "$line"
  if [[ "$line" == *FAIL* || "$line" == *failed* ]]; then status=1; failed=$((failed + 1)); continue; fi
  read -r n p o <<<"$(sed -E 's/.*, *([0-9]+) flights, *([0-9]+) on the pad, ([0-9]+) off it.*/\1 \2 \3/' <<<"$line")"
  total=$((total + n)) pad=$((pad + p)) off=$((off + o))
done
echo "seeds $first-$last, $duration each: $total flights, $pad on the pad, $off off it (reported), $failed seeds failed"
exit "$status"
