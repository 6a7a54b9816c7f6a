#!/usr/bin/env bash
# The global start (issue 15, item 2) on explored maps: the robot is put at the midpoint of each
# edge of the map it explored (a place it can stand, between two nodes: up to metres from either)
# with a heading from a fixed-seed generator, given the map and no --map-start, and must find
# itself. Counts located within 0.3 m and 0.1 rad of the truth; located within 2 m and 0.5 rad
# (the report worlds' explored maps are themselves off by a metre or more, docs/benchmarks/mission.md,
# and a start consistent with such a map is that far from the truth); rejected (ambiguous or not
# found: the robot does not move, which is safe); and wrong place (beyond: the dangerous outcome).
#   scripts/bench_global_start.sh MISSION_OUT [EDGES_PER_WORLD]
# MISSION_OUT is scripts/bench_mission.sh's output folder (its WORLD/map.tpm files); each
# start's outcome goes to MISSION_OUT/WORLD.global_start.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
in=${1:?usage: scripts/bench_global_start.sh MISSION_OUT [EDGES_PER_WORLD]}
per=${2:-12}
bin=${TOPONAV_BIN:-build/toponav}
fp=../shared/data/floorplans
worlds=(config/worlds/two_rooms.yaml "$fp"/explore_bench/room_with_corner.yaml
        "$fp"/explore_bench/loop_with_corridor.yaml "$fp"/explore_bench/corridor.yaml
        "$fp"/explore_bench/loop.yaml)
printf '| set | world | starts | located within 0.3 m, 0.1 rad | located within 2 m, 0.5 rad | rejected (ambiguous / not found) | wrong place | error mean / max of the first (m) | time to locate mean (s) |\n'
printf '|---|---|---|---|---|---|---|---|---|\n'
for w in "${worlds[@]}"; do
  name=$(basename "$w" .yaml)
  map="$in/$name/map.tpm"
  [ -f "$map" ] || continue
  labels=()
  [ -f "${w%.yaml}.labels.json" ] && labels=(--labels "${w%.yaml}.labels.json")
  d=$(mktemp -d)
  # Edge midpoints in the world (map frame placed by the map's world origin), seeded headings.
  python3 scripts/map_nodes.py starts "$map" "$per" > "$d/starts.txt"
  origin=$("$bin" map info "$map" | sed -n 's/^world origin (simulation) (\(.*\), \(.*\), \(.*\))$/\1 \2 \3/p')
  [ -n "$origin" ] || { echo "| | $name | the map has no world origin |"; continue; }
  # Each search tries the seeds of every node (global_start.h: a 1.25 m grid over the free space
  # the nodes saw), one match per 100 ms step, up to 3 times when ambiguous: 1.5 s
  # per node leaves room for that, plus the first scans.
  nodes=$("$bin" map info "$map" | sed -n 's/^nodes \([0-9]*\) .*/\1/p')
  duration=$((20 + 3 * nodes / 2))
  i=0
  while read -r mx my yaw; do
    read -r ox oy oyaw <<<"$origin"
    start=$(python3 -c "import math; c,s=math.cos($oyaw),math.sin($oyaw); print(f'{$ox + c*$mx - s*$my:.3f},{$oy + s*$mx + c*$my:.3f},{$oyaw + $yaw:.3f}')")
    "$bin" sim --config config/kobuki.yaml --world "$w" "${labels[@]}" --map "$map" \
      --start "$start" --route-to 0,0,0 --duration-s "$duration" --out "$d/$i" > "$d/$i.log" 2>&1 || true
    i=$((i + 1))
  done < "$d/starts.txt"
  set=report
  [ "$name" = two_rooms ] && set=tuning
  python3 - "$d" "$i" "$set" "$name" "$in" <<'PY'
import json, math, os, sys
d, n, tag, name = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
detail = open(os.path.join(sys.argv[5], name + ".global_start.txt"), "w")
located = near = amb = nf = wrong = 0
errs, times = [], []
for i in range(n):
    p = os.path.join(d, str(i), "summary.json")
    if not os.path.exists(p):
        nf += 1
        continue
    g = json.load(open(p)).get("global_start") or {}
    detail.write(f"{i} {g.get('state')} truth {g.get('truth')} pose {g.get('pose')} "
                 f"error_m {g.get('error_m')} fit {g.get('best_fit')} other {g.get('runner_up_fit')}\n")
    if g.get("state") == "located":
        if g["error_m"] <= 0.3 and g["error_rad"] <= 0.1:
            located += 1
            errs.append(g["error_m"])
            times.append(g.get("at_s", 0))
        elif g["error_m"] <= 2.0 and g["error_rad"] <= 0.5:
            near += 1
        else:
            wrong += 1
    elif g.get("state") == "ambiguous":
        amb += 1
    else:
        nf += 1
mean = lambda v: sum(v) / len(v) if v else float("nan")
print(f"| {tag} | {name} | {n} | {located} | {near} | {amb + nf} ({amb} / {nf}) | {wrong} | "
      f"{mean(errs):.3f} / {max(errs) if errs else float('nan'):.3f} | {mean(times):.1f} |")
PY
  rm -rf "$d"
done
