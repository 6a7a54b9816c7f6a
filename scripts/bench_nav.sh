#!/usr/bin/env bash
# Runs `toponav bench nav` over a folder of scenarios (default: config/scenarios/nav) and prints,
# per scenario and planner (both from the same run) and in total: goals arrived of the reachable
# ones, collisions, time, normalized path length, arrival heading error and controller CPU
# p50/p99 (scripts/bench_nav_tables.py). With --barn DIR it runs every BARN world in DIR instead
# and prints the challenge's success, collisions, time and both scores (2022-2025 and 2026).
# With --config F every run uses that config (default: the built-in defaults, which localize on
# the robot's own scans, localization.keyframes, and plan A* + DWA's A* on a worker,
# nav.astar_on_worker; config/kobuki.yaml: the same with the camera on;
# config/thesis_baseline.yaml: on odometry, A* inline on a 24 m window, as the thesis ran it).
#   scripts/bench_nav.sh [SCENARIO_DIR] [--barn WORLD_DIR] [--config F] [--json OUT.json]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/toponav
[[ -x $BIN ]] || bash scripts/build.sh >/dev/null
DIR=config/scenarios/nav
BARN=""
OUT=""
CONFIG=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --barn) BARN=$2; shift 2 ;;
    --json) OUT=$2; shift 2 ;;
    --config) CONFIG=(--config "$2"); shift 2 ;;
    *) DIR=$1; shift ;;
  esac
done
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# run_all OPTION EXTENSION FILE...: one `bench nav OPTION FILE` per file, with progress.
run_all() {
  local option=$1 ext=$2 i=0
  shift 2
  for f in "$@"; do
    i=$((i + 1))
    printf '\r[%d/%d] %s' "$i" "$#" "$(basename "$f")" >&2
    "$BIN" bench nav "${CONFIG[@]}" "$option" "$f" --json --out "$TMP/run" > "$TMP/$(basename "$f" "$ext").json"
  done
}
if [[ -n $BARN ]]; then
  run_all --world .world "$BARN"/world_*.world
else
  run_all --scenario .yaml "$DIR"/*.yaml
fi
echo >&2
python3 scripts/bench_nav_tables.py "$TMP" "$OUT"
