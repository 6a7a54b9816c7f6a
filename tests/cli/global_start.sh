#!/bin/sh
# global_start.sh TOPONAV SOURCE_DIR OUT: a map run with no --map-start finds the robot on the map
# (issue 15, item 2). Explore the built-in world, then
#  1. start the robot elsewhere (the other room, turned): it must find itself within 5 cm and
#     1 degree, route home, and the log must replay bit for bit (the search runs in a task);
#  2. explore a plain rectangular room, whose every pose looks like its half-turn mirror image
#     to the laser and the unpainted camera: the start must be rejected as ambiguous, naming both
#     poses, outcome not_localized (exit 1), and the robot must not have moved.
set -eu
bin=$1 src=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
cfg="$src/config/kobuki.yaml"
world="$src/config/worlds/two_rooms.yaml"
labels="$src/config/worlds/two_rooms.labels.json"
"$bin" sim --config "$cfg" --world "$world" --labels "$labels" --mission explore \
  --save-map "$out/map.tpm" --out "$out/explore" > "$out/explore.log"
"$bin" sim --config "$cfg" --world "$world" --labels "$labels" --map "$out/map.tpm" \
  --start 8.0,4.0,2.0 --route-to 0,0,0 --duration-s 60 --record --out "$out/away" \
  > "$out/away.log" 2>&1
grep -q "global start: at " "$out/away.log"
python3 - "$out/away/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
g = s["global_start"]
assert g["state"] == "located" and g["final"], g
assert g["error_m"] < 0.05 and g["error_rad"] < 0.0175, g
r = s["route"]
assert r["outcomes"][-1] == "arrived" and r["final_position_error_m"] < 0.3, r
assert s["collisions"] == 0
PY
"$bin" replay "$out/away/run.bag" --verify | grep -q "every channel hash matches"

# A 6 m x 4 m empty room (map_server PGM, 5 cm cells, a wall of one cell).
python3 - "$out" <<'PY'
import sys
out = sys.argv[1]
w, h = 140, 100  # 7 m x 5 m image, room inside
rows = []
for y in range(h):
    row = bytearray()
    for x in range(w):
        inside = 10 <= x < 130 and 10 <= y < 90
        wall = inside and (x in (10, 129) or y in (10, 89))
        row.append(0 if wall or not inside else 254)
    rows.append(bytes(row))
open(f"{out}/box.pgm", "wb").write(b"P5\n%d %d\n255\n" % (w, h) + b"".join(rows))
open(f"{out}/box.yaml", "w").write(
    "image: box.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
PY
"$bin" sim --config "$cfg" --world "$out/box.yaml" --mission explore --save-map "$out/box.tpm" \
  --out "$out/box_explore" > "$out/box_explore.log"
set +e
"$bin" sim --config "$cfg" --world "$out/box.yaml" --map "$out/box.tpm" --start 2.3,1.8,0.7 \
  --route-to 0,0,0 --duration-s 60 --out "$out/box" > "$out/box.log" 2>&1
rc=$?
set -e
test "$rc" -eq 1
grep -q "global start rejected after 3 tries: ambiguous between" "$out/box.log"
grep -q "^outcome: not_localized (exit 1): global start rejected" "$out/box.log"
grep -q "give --map-start" "$out/box.log"
python3 - "$out/box/summary.json" <<'PY'
import json, math, sys
s = json.load(open(sys.argv[1]))
g = s["global_start"]
assert g["state"] == "ambiguous" and g["final"], g
assert s["outcome"] == "not_localized" and s["exit_code"] == 1, s["outcome"]
t = s["truth_final"]
assert math.hypot(t["x_m"] - 2.3, t["y_m"] - 1.8) < 0.01, t  # it never moved
assert s["duration_s"] < 30, s["duration_s"]  # the run ended when the start was rejected
PY
