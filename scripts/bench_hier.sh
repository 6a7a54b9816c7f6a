#!/usr/bin/env bash
# The hierarchical route search on every graph of docs/benchmarks/hierarchy.md, one JSON per graph in OUT
# and a Markdown table of the certified search (issue 14, item 6) against RHPS, the exact
# overlay and our Dijkstra, all in the same run:
#   scripts/bench_hier.sh OUT [--big] [--quick]
# --big adds the 1e6-node indoor graph (about 3 GB of arcs while it loads); --quick leaves out
# the Moving AI maze (8010 problems: Dijkstra and A* take about 10 minutes there).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: scripts/bench_hier.sh OUT [--big] [--quick]}
shift
big=0 quick=0
for a in "$@"; do
  case $a in
    --big) big=1 ;;
    --quick) quick=1 ;;
    *) echo "unknown option $a" >&2; exit 2 ;;
  esac
done
bin=${TOPONAV_BIN:-$here/build/toponav}
data=${TOPONAV_DATA:-$here/../shared/data}
mkdir -p "$out"
run() {  # NAME ARGS...
  local name=$1
  shift
  echo "bench hier: $name" >&2
  "$bin" bench hier "$@" --json >"$out/$name.json"
}
sizes=(1459 10000 100000)
[ "$big" = 1 ] && sizes+=(1000000)
for n in "${sizes[@]}"; do
  "$bin" gen-graph --nodes "$n" --seed 1 --out "$out/indoor_$n" >/dev/null
  run "indoor_$n" --gr "$out/indoor_$n.gr" --co "$out/indoor_$n.co" \
    --places "$out/indoor_$n.places.txt" --random 100 --seed 1
done
maps=(arena arena2 Berlin_0_256)
[ "$quick" = 1 ] || maps+=(maze512-32-9)
for m in "${maps[@]}"; do
  run "movingai_$m" --movingai "$data/movingai/$m.map" --scen "$data/movingai/$m.map.scen"
done
for floor in Freiburg/seq1 Freiburg/seq2 Freiburg/seq3 Saarbrucken/seq1 Saarbrucken/seq2 \
  Saarbrucken/seq3 Saarbrucken/seq4; do
  dir="$data/floorplans/cold/$floor"
  [ -d "$dir" ] || continue
  stem="$out/cold_${floor//\//_}"
  "$bin" gen-graph --from-map "$dir/map.yaml" --labels "$dir/labels.json" --out "$stem" >/dev/null
  run "cold_${floor//\//_}" --gr "$stem.gr" --co "$stem.co" --places "$stem.places.txt" \
    --random 500 --seed 1
done
/usr/bin/python3 - "$out" <<'PY'
import glob, json, os, sys
rows = []
print("| graph | nodes | certified p50 / p99 (us) | gap mean / max | answered by RHPS + bound / refinement / bounded search | RHPS gap mean / max | exact p50 (us) | Dijkstra p50 (us) | Dijkstra / certified (p50) | landmarks |")
print("|---|---|---|---|---|---|---|---|---|---|")
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*.json"))):
    d = json.load(open(path))
    m = {x["name"]: x for x in d["methods"]}
    c, r, e, k = m["certified"], m["rhps"], m["exact"], d["certified"]
    print("| %s | %d | %.1f / %.0f | %.2f %% / %.2f %% | %d / %d / %d | %.1f %% / %.0f %% | %.1f | %.0f | %.1f | %d |" % (
        os.path.basename(path)[:-5], d["nodes"], c["query_us_p50"], c["query_us_p99"],
        100 * c["gap_mean"], 100 * c["gap_max"], k["certified_rhps"], k["certified_refined"],
        k["searched"], 100 * r["gap_mean"], 100 * r["gap_max"], e["query_us_p50"],
        m["dijkstra"]["query_us_p50"], m["dijkstra"]["query_us_p50"] / max(1e-9, c["query_us_p50"]),
        k["landmarks"]))
PY
