#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the whole mission on the simulated
# Kobuki in the built-in world (two rooms and a corridor), with no ground truth in the loop:
#   1. explore it from nothing by vantage points (thesis chapter 3), detect and learn its places
#      (appendix D), build the SLINK hierarchy (chapter 5) and save the map file;
#   2. draw and export the map (map.png, its dendrogram, a map_server grid);
#   3. a second run loads the map, localizes on it (camera + laser, EKF, chapter 4) and drives a
#      tour of goals (config/scenarios/demo_tour.yaml), each routed over the map, with the
#      scenario's appearing obstacle, laser dropout and corrupt base bytes;
# records both runs and verifies both replays bit for bit, prints one line per stage and writes
# OUT/summary.json (sections exploration, places, hierarchy, navigation, localization).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh toponav  # the binary alone: the tests are scripts/test.sh's
out="${1:-out/demo}"
bin=./build/toponav
rm -rf "$out"
mkdir -p "$out"
$bin check-config config/kobuki.yaml > "$out/check_config.txt"
echo "[1/4] exploring the built-in world from nothing ..."
# The rooms are painted apart (config/worlds/two_rooms.labels.json), as real rooms look apart.
labels=config/worlds/two_rooms.labels.json
$bin sim --config config/kobuki.yaml --world config/worlds/two_rooms.yaml --labels $labels \
  --mission explore --save-map "$out/map.tpm" --record --out "$out/explore" > "$out/explore.log"
$bin replay "$out/explore/run.bag" --verify > "$out/explore_replay.log"
echo "[2/4] the map ..."
$bin map info "$out/map.tpm" > "$out/map_info.txt"
$bin map png "$out/map.tpm" --labels $labels --out "$out/map.png" > /dev/null
$bin map export "$out/map.tpm" --pgm "$out/map_grid" > /dev/null
echo "[3/4] localizing on the map and touring it ..."
$bin sim --config config/kobuki.yaml --scenario config/scenarios/demo.yaml --labels $labels \
  --map "$out/map.tpm" --goals config/scenarios/demo_tour.yaml --duration-s 300 --record \
  --out "$out/tour" \
  > "$out/tour.log"
$bin replay "$out/tour/run.bag" --verify > "$out/tour_replay.log"
echo "[4/4] figures"
python3 - "$out" <<'PY'
import json, re, sys
out = sys.argv[1]
ex = json.load(open(f"{out}/explore/summary.json"))
tour = json.load(open(f"{out}/tour/summary.json"))
info = open(f"{out}/map_info.txt").read()
e = ex["exploration"]
places = int(re.search(r"^places (\d+)", info, re.M).group(1))
levels_line = re.search(r"^levels (\d+):(.*)$", info, re.M)
levels = int(levels_line.group(1))
sizes = [int(x.split(" at ")[0]) for x in levels_line.group(2).split(",") if x.strip()]
t = tour["tour"]
arrived = [g for g in t["goals"] if g["outcome"] == "arrived"]
heading = sum(g["heading_error_rad"] for g in arrived) / max(1, len(arrived))
position = sum(g["position_error_m"] for g in arrived) / max(1, len(arrived))
loc = tour["localization"]
def overruns(s):
    return {x["name"]: x["overruns"] for x in s.get("tasks", []) if x.get("overruns", 0) > 0}
summary = {
    "exploration": {k: e[k] for k in ["coverage", "overlap", "nodes", "finished", "end",
                                      "path_length_m", "t90_s", "node_error_m_mean",
                                      "node_error_m_max", "explore_us_p99"]},
    "places": {"places": places, "detector": "places.* (config/kobuki.yaml)"},
    "hierarchy": {"levels": levels, "level_sizes": sizes,
                  "routes": ex.get("map", {}).get("hierarchy_routes")},
    "navigation": {"goals_total": t["goals_total"], "goals_arrived": t["goals_arrived"],
                   "mean_heading_error_rad": heading, "mean_position_error_m": position,
                   "collisions": tour["collisions"], "goals": t["goals"]},
    "localization": dict(loc, global_start=tour.get("global_start")),
    "overruns": {"explore_run": overruns(ex), "tour_run": overruns(tour)},
    "missed_frames": {"explore_run": ex.get("missed_frames", 0), "tour_run": tour.get("missed_frames", 0)},
    "run_hashes": {"explore": ex["run_hash"], "tour": tour["run_hash"]},
}
json.dump(summary, open(f"{out}/summary.json", "w"), indent=1)
print(f"exploration: coverage {e['coverage']:.3f}, {e['nodes']} nodes, overlap {e['overlap']:.1f},"
      f" {'finished' if e['finished'] else 'not finished'} ({e['end']}), node error"
      f" {e['node_error_m_mean']:.3f} m mean, collisions {ex['collisions']}")
hr = ex.get("map", {}).get("hierarchy_routes") or {}
print(f"places: {places} learned; hierarchy: {levels} levels {sizes}"
      + (f"; over its {hr['pairs']} node pairs the exact hierarchical search is within"
         f" {100 * hr['exact_gap_max']:.3f} % of Dijkstra, the optimistic one"
         f" {100 * hr['optimistic_gap_mean']:.2f} % on average" if hr else ""))
print(f"navigation: {t['goals_arrived']}/{t['goals_total']} tour goals routed over the map,"
      f" mean arrival error {position:.3f} m / {heading:.3f} rad, collisions {tour['collisions']}")
gs = tour.get("global_start") or {}
if gs:
    print(f"global start (no start pose given): {gs['state']} after {gs.get('at_s', 0):.1f} s,"
          f" {gs.get('error_m', float('nan')):.3f} m / {gs.get('error_rad', float('nan')):.4f} rad from"
          f" the truth, {gs['candidates']} candidate nodes")
print(f"localization: map-pose error mean {loc['error_m_mean']:.3f} m / {loc['error_rad_mean']:.4f} rad"
      f" (max {loc['error_m_max']:.3f} m), {loc['fused']} fixes fused, {loc['gated']} gated")
for run, o in summary["overruns"].items():
    print(f"budget ({run}): " + (", ".join(f"{k} overran {v}x" for k, v in o.items()) or "no overrun")
          + f", {summary['missed_frames'][run]} missed frames")
PY
for r in explore tour; do
  grep -q "every channel hash matches" "$out/${r}_replay.log" && echo "replay ($r): bit for bit"
done
echo
echo "outputs: $out/summary.json (the mission's figures), $out/map.tpm (the map file) and"
echo "         $out/map.png, $out/map_dendrogram.png, $out/map_grid.yaml (map_server),"
echo "         $out/explore/map.png (coverage), $out/tour/run.png (the tour), $out/tour/panorama.png,"
echo "         $out/explore/run.bag, $out/tour/run.bag (ROS 1 bags: Foxglove, PlotJuggler, rqt_bag)"
