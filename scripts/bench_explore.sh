#!/usr/bin/env bash
# Runs `toponav bench explore --starts 4` (both methods from four starts spread over each world)
# and prints tables like thesis tables 3.1 and 3.2 for the vantage-point explorer and the frontier
# peer: start, nodes, path length, coverage with and without overlap, plus T90, the path to 95 %
# coverage, the end and the node error; then each world's averages and the vantage/frontier
# ratios. Worlds are tagged tuning or report (docs/benchmarks/exploration.md): the three Explore-Bench worlds
# the parameters were tuned on, and everything else.
#   scripts/bench_explore.sh [--out DIR] [--jobs N] [--config F] [WORLD.yaml ...]
# Default worlds: the built-in two rooms, the six Explore-Bench blueprints, Willow Garage and the
# seven COLD floors in ../shared/data/floorplans/.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${TOPONAV_BIN:-build/toponav}  # another binary (a copy, while you rebuild)
[[ -x $BIN ]] || bash scripts/build.sh >/dev/null
OUT=out/bench_explore
JOBS=2
CONFIG=()
WORLDS=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) OUT=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    --config) CONFIG=(--config "$2"); shift 2 ;;
    *) WORLDS+=("$1"); shift ;;
  esac
done
FP=../shared/data/floorplans
if [[ ${#WORLDS[@]} -eq 0 ]]; then
  WORLDS=(config/worlds/two_rooms.yaml "$FP"/explore_bench/*.yaml "$FP"/willow/*.yaml
          "$FP"/cold/*/*/map.yaml)
fi
mkdir -p "$OUT"
name() { local p=${1%.yaml}; p=${p##*floorplans/}; p=${p##*/config/}; p=${p#config/}; echo "${p//\//_}"; }
i=0
for w in "${WORLDS[@]}"; do
  i=$((i + 1))
  n=$(name "$w")
  echo "$w $n"
done | xargs -P "$JOBS" -L 1 bash -c '
  "$0" bench explore --world "$1" --starts 4 '"${CONFIG[*]:-}"' --json --out "'"$OUT"'/$2" \
    > "'"$OUT"'/$2.json" 2> "'"$OUT"'/$2.err" || echo "bench explore $1: failed, see '"$OUT"'/$2.err" >&2
  echo "done $2" >&2' "$BIN"
python3 - "$OUT" <<'PY'
import glob, json, sys
TUNING = {"explore_bench_corner", "explore_bench_loop", "explore_bench_room"}
out = sys.argv[1]
def f(v, fmt="{:.1f}"):
    return "-" if v is None else fmt.format(v)
totals = {}
for path in sorted(glob.glob(out + "/*.json")):
    name = path.split("/")[-1][:-5]
    try:
        d = json.load(open(path))
    except ValueError:
        continue
    split = "tuning" if any(name.endswith(t) for t in TUNING) else "report"
    print(f"\n## {name} ({split})")
    for method in ("vantage", "frontier"):
        print(f"\n{method}: start | nodes | path m | coverage with overlap % | without % | T90 s | path to 95 % m | end | node error m")
        rows = []
        for s in d["starts"]:
            for r in s["runs"]:
                if r["method"] != method:
                    continue
                rows.append(r)
                print(f"({s['start'][0]:.1f}, {s['start'][1]:.1f}) | {r['nodes']} | {r['path_length_m']:.0f} | "
                      f"{100 * r['overlap']:.1f} | {100 * r['coverage']:.1f} | {f(r['t90_s'])} | {f(r['path_to_95_m'])} | "
                      f"{r['end']} | {r['node_error_m_mean']:.3f}")
                totals.setdefault((split, method), []).append(r)
        if rows:
            avg = lambda k: sum(r[k] for r in rows) / len(rows)
            print(f"average | {avg('nodes'):.1f} | {avg('path_length_m'):.0f} | {100 * avg('overlap'):.1f} | {100 * avg('coverage'):.1f} |")
print("\n## summary (every world and start)")
for split in ("tuning", "report"):
    v, fr = totals.get((split, "vantage"), []), totals.get((split, "frontier"), [])
    if not v:
        continue
    def mean(rows, k):
        vals = [r[k] for r in rows if r[k] is not None]
        return sum(vals) / len(vals) if vals else None
    print(f"{split}: runs {len(v)}; coverage min vantage {min(r['coverage'] for r in v):.3f} frontier "
          f"{min(r['coverage'] for r in fr):.3f}; overlap mean vantage {mean(v, 'overlap'):.2f} frontier {mean(fr, 'overlap'):.2f}; "
          f"finished vantage {sum(r['finished'] for r in v)}/{len(v)} frontier {sum(r['finished'] for r in fr)}/{len(fr)}; "
          f"collisions {sum(r['collisions'] for r in v)} / {sum(r['collisions'] for r in fr)}; "
          f"node error mean {mean(v, 'node_error_m_mean'):.3f} m; explore p99 max vantage {max(r['explore_us_p99'] for r in v):.0f} "
          f"frontier {max(r['explore_us_p99'] for r in fr):.0f} us")
    pairs = [(a, b) for a, b in zip(v, fr)]
    for k in ("t90_s", "path_to_95_m"):
        ratios = [a[k] / b[k] for a, b in pairs if a[k] and b[k]]
        ratios.sort()
        if ratios:
            print(f"  {k}: vantage / frontier median {ratios[len(ratios) // 2]:.2f}, mean {sum(ratios) / len(ratios):.2f} over {len(ratios)} pairs with both")
PY
