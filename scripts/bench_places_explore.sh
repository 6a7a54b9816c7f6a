#!/usr/bin/env bash
# Places on the robot's own exploration (docs/benchmarks/places.md, "Places on the robot's own
# exploration"): `toponav bench places --explore` on every shared COLD floor, the robot exploring
# from the world's default start with the camera (config/kobuki.yaml unless --config), the places
# learned online scored against the labelled rooms frame by frame. One table, the split as in
# scripts/bench_places.sh (tuning: Freiburg seq1, Saarbrucken seq1; report: the other five).
# About 2-3 minutes per floor, two floors at a time.
#   scripts/bench_places_explore.sh [--out DIR] [--config F] [--jobs N]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${TOPONAV_BIN:-build/toponav}
[[ -x $BIN ]] || bash scripts/build.sh >/dev/null
OUT=out/bench_places_explore
CONFIG=config/kobuki.yaml
JOBS=2
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) OUT=$2; shift 2 ;;
    --config) CONFIG=$2; shift 2 ;;
    --jobs) JOBS=$2; shift 2 ;;
    *) echo "bench_places_explore.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
FP=../shared/data/floorplans
mkdir -p "$OUT"
for dir in "$FP"/cold/*/seq*/; do
  floor=$(basename "$(dirname "$dir")")_$(basename "$dir")
  echo "$dir $floor"
done | xargs -P "$JOBS" -L 1 bash -c '
  "$0" bench places --world "$1/map.yaml" --labels "$1/labels.json" --explore \
    --config "'"$CONFIG"'" --out "'"$OUT"'/$2" --json > "'"$OUT"'/$2.json" 2> "'"$OUT"'/$2.err" ||
    echo "bench places --explore $1: failed, see '"$OUT"'/$2.err" >&2
  echo "done $2" >&2' "$BIN"
python3 - "$OUT" <<'PY'
import glob, json, os, sys
TUNING = {"Freiburg_seq1", "Saarbrucken_seq1"}
def f(v):
    return "-" if v is None else f"{v:.2f}"
print("| set | floor | nodes | coverage | frames | room visits | places detected | boundary F1 (P / R) | over / under seg | revisits | recognition precision / recall | added in place / rebuilds | add place p50 / p99 (us) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
rows = []
for path in glob.glob(os.path.join(sys.argv[1], "*.json")):
    name = os.path.basename(path)[:-5]
    try:
        d = json.load(open(path))
    except ValueError:
        continue
    rows.append(("tuning" if name in TUNING else "report", name, d))
for split, name, d in sorted(rows, key=lambda r: (r[0] != "tuning", r[1])):
    print(f"| {split} | {name} | {d['nodes']} | {d['coverage']:.2f} | {d['frames']} | {d['room_visits']}"
          f" | {d['places_detected']} | {d['boundary_f1']:.2f} ({d['boundary_precision']:.2f} /"
          f" {d['boundary_recall']:.2f}) | {d['over_segmentation']:.2f} / {d['under_segmentation']:.2f}"
          f" | {d['revisits']} | {f(d['recognition_precision'])} / {f(d['recognition_recall'])}"
          f" | {d['added_in_place']} / {d['rebuilds']} | {d['add_place_us_p50']:.0f} /"
          f" {d['add_place_us_p99']:.0f} |")
PY
