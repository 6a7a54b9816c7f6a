#!/bin/sh
# map_mission.sh TOPONAV SOURCE_DIR OUT: the whole mission in two runs, as scripts/demo.sh runs it
# but shorter. Explore the built-in world from nothing with the robot config (camera on), save
# the map file; check it with `map info`, draw and export it; then load it, localize on it and
# route a two-goal tour across both rooms. Both runs must replay bit for bit; the tour must
# arrive with no collision and localize within 0.1 m of the truth in the map's frame.
set -eu
bin=$1 src=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
"$bin" sim --config "$src/config/kobuki.yaml" --world "$src/config/worlds/two_rooms.yaml" \
  --mission explore --save-map "$out/map.tpm" --record --out "$out/explore" > "$out/explore.log"
grep -q "^map $out/map.tpm: " "$out/explore.log"
"$bin" map info "$out/map.tpm" > "$out/info.txt"
grep -q "with an appearance descriptor" "$out/info.txt"
"$bin" map png "$out/map.tpm" --out "$out/map.png" > /dev/null
test -s "$out/map.png"
"$bin" map export "$out/map.tpm" --pgm "$out/grid" > /dev/null
grep -q "^image: grid.pgm" "$out/grid.yaml"
"$bin" sim --world "$out/grid.yaml" --duration-s 1 --out "$out/on_grid" > /dev/null
printf 'goals:\n  - {x: -2.0, y: -1.8, yaw: 1.57}\n  - {x: 3.5, y: 1.8, yaw: 0.0}\n' > "$out/tour.yaml"
"$bin" sim --config "$src/config/kobuki.yaml" --world "$src/config/worlds/two_rooms.yaml" \
  --map "$out/map.tpm" --goals "$out/tour.yaml" --duration-s 150 --record --out "$out/tour" \
  > "$out/tour.log"
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
e = json.load(open(out + "/explore/summary.json"))
n = e["map"]
assert n["nodes"] >= 5 and n["error"] == "", n
# The places were learned as the robot explored: the hierarchy grew in place at least once, every
# node got a place (the one the recorded stream gives after the mission), and the grown
# hierarchy's routes are a flat Dijkstra's; the saved map keeps those places.
o = e["exploration"]["online_places"]
assert o["nodes_placed"] == n["nodes"] == o["nodes_placed_as_after_mission"], o
assert o["added_in_place"] >= 1 and o["places"] == n["places"] >= 2, (o, n)
assert o["route_pairs_checked"] > 0 and o["route_max_gap_to_dijkstra"] < 1e-9, o
s = json.load(open(out + "/tour/summary.json"))
t = s["tour"]
assert t["goals_arrived"] == 2, t
assert s["collisions"] == 0, s["collisions"]
for g in t["goals"]:
    assert g["position_error_m"] < 0.3, g
loc = s["localization"]
assert loc["error_m_mean"] < 0.1, loc
# Routed through the map's hierarchy (its learned places), as long as the flat Dijkstra's routes.
h = s["route_hierarchy"]
assert h["through_hierarchy"] and h["routes"] >= 2 and h["gap_to_flat_max"] <= 0.01, h
# No --map-start: it found itself where the mapping mission started.
g = s["global_start"]
assert g["state"] == "located" and g["error_m"] < 0.05, g
PY
# The same two missions as scenario files (`mission:`): paths beside the scenario, the saved map
# in the output folder.
# The start where --world alone puts the robot (the free spot nearest the centre).
start='start: {x: 5.025, y: 3.0250000000000004, yaw: 0.0}'
printf 'world: %s\n%s\nmission: {kind: explore, save_map: s.tpm}\n' \
  "$src/config/worlds/two_rooms.yaml" "$start" > "$out/explore_scenario.yaml"
"$bin" sim --config "$src/config/kobuki.yaml" --scenario "$out/explore_scenario.yaml" \
  --out "$out/s_explore" > "$out/s_explore.log"
grep -q "^map $out/s_explore/s.tpm: " "$out/s_explore.log"
cmp "$out/s_explore/s.tpm" "$out/map.tpm"  # the same run as the command line's: the same map
printf 'world: %s\n%s\nmission: {kind: map, map: s_explore/s.tpm, route_to: {x: 3.5, y: 1.8}}\n' \
  "$src/config/worlds/two_rooms.yaml" "$start" > "$out/route_scenario.yaml"
"$bin" sim --config "$src/config/kobuki.yaml" --scenario "$out/route_scenario.yaml" \
  --duration-s 80 --out "$out/s_route" > "$out/s_route.log"
python3 - "$out" <<'PY'
import json, sys
r = json.load(open(sys.argv[1] + "/s_route/summary.json"))["route"]
# route_to is reported in the world: the map's (3.5, 1.8) from the start (5.025, 3.025).
assert abs(r["route_to"][0] - 8.525) < 1e-6 and abs(r["route_to"][1] - 4.825) < 1e-6, r
assert r["final_position_error_m"] < 0.3, r
PY
# The thesis's localization protocol on the nodes the robot explored (bench loc --map): the laser
# matches every test pose to its nearest node within 2 cm of the truth, node errors included.
"$bin" bench loc --scenario "$src/config/scenarios/demo.yaml" --map "$out/map.tpm" --json \
  2> /dev/null > "$out/loc.json"
python3 - "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1] + "/loc.json"))
assert d["reference_nodes"].startswith("map ") and d["test_poses"] >= 20, d
assert d["laser"]["ok_rate"] >= 0.9 and d["laser"]["error_m_mean"] < 0.02, d["laser"]
PY
"$bin" replay "$out/explore/run.bag" --verify | grep -q "every channel hash matches"
"$bin" replay "$out/tour/run.bag" --verify | grep -q "every channel hash matches"
