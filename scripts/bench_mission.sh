#!/usr/bin/env bash
# The whole mission on several worlds (docs/benchmarks/mission.md): explore each
# from nothing and save the map, then a second run localizes on the map and tours goals routed
# over it: every node of the map but the first, visited last-recorded first (so that the tour
# crosses the explored place back and forth). Both runs are recorded and their replays verified.
# Tuning set: the built-in world (config/worlds/two_rooms.yaml, where the route attach and the
# visibility edges were designed); report set: everything else. Prints one row per world.
# Usage: scripts/bench_mission.sh [OUT]  (TOPONAV_BIN: another binary, e.g. a copy)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bench_mission}"
bin=${TOPONAV_BIN:-build/toponav}
source scripts/mission_worlds.sh
mkdir -p "$out"
printf '| set | world | nodes | places | levels | tour goals | arrived | collisions | arrival error (m) | loc error mean / max (m) | replays |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|\n'
for w in "${mission_worlds[@]}"; do
  name=$(basename "$w" .yaml)
  d="$out/$name"
  rm -rf "$d"
  mkdir -p "$d"
  labels=()
  [ -f "${w%.yaml}.labels.json" ] && labels=(--labels "${w%.yaml}.labels.json")
  "$bin" sim --config config/kobuki.yaml --world "$w" "${labels[@]}" --mission explore \
    --save-map "$d/map.tpm" --record --out "$d/explore" > "$d/explore.log" 2>&1 || true  # outcome in its summary
  python3 scripts/map_nodes.py tour "$d/map.tpm" "$d/tour.yaml"
  goals=$(grep -c "x:" "$d/tour.yaml" || true)
  if [ "$goals" -eq 0 ]; then
    echo "| | $name | 1 | | | 0 (one node: nothing to tour) | | | | | |"
    continue
  fi
  "$bin" sim --config config/kobuki.yaml --world "$w" "${labels[@]}" --map "$d/map.tpm" --map-start 0,0,0 \
    --goals "$d/tour.yaml" --duration-s $((60 + 40 * goals)) --record --out "$d/tour" \
    > "$d/tour.log" 2>&1 || echo "| | $name | tour run failed: $(tail -1 "$d/tour.log") |"
  ok=0
  for r in explore tour; do
    "$bin" replay "$d/$r/run.bag" --verify 2>/dev/null | grep -q "every channel hash matches" && ok=$((ok + 1))
  done
  set_name=report
  [ "$name" = two_rooms ] && set_name=tuning
  [ "$name" = loop ] && set_name="report (exploration tuning)"
  python3 - "$d" "$name" "$set_name" "$ok" <<'PY'
import json, re, sys
d, name, set_name, ok = sys.argv[1:]
e = json.load(open(f"{d}/explore/summary.json"))
t = json.load(open(f"{d}/tour/summary.json"))
m = e["map"]
tour = t.get("tour", {"goals_total": 0, "goals_arrived": 0, "goals": []})
arr = [g["position_error_m"] for g in tour["goals"] if g["outcome"] == "arrived"]
loc = t.get("localization", {})
print(f"| {set_name} | {name} | {m['nodes']} | {m['places']} | {m['levels']} | {tour['goals_total']}"
      f" | {tour['goals_arrived']} | {t['collisions']} | {sum(arr) / max(1, len(arr)):.3f}"
      f" | {loc.get('error_m_mean', float('nan')):.3f} / {loc.get('error_m_max', float('nan')):.3f}"
      f" | {ok}/2 |")
PY
done
