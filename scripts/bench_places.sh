#!/usr/bin/env bash
# Place detection, recognition and learning (thesis appendix D) along every shared COLD node
# sequence: `toponav bench places` per sequence, then one table per split (docs/benchmarks/places.md,
# "Places"). Tuning split: the floors Freiburg seq1 and Saarbrucken seq1 (every sequence through
# them); report split: the other five floors. The places.* defaults were tuned on the tuning
# split only.
#   scripts/bench_places.sh [--out DIR] [--config F]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${TOPONAV_BIN:-build/toponav}
[[ -x $BIN ]] || bash scripts/build.sh >/dev/null
OUT=out/bench_places
CONFIG=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) OUT=$2; shift 2 ;;
    --config) CONFIG=(--config "$2"); shift 2 ;;
    *) echo "bench_places.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
FP=../shared/data/floorplans
mkdir -p "$OUT"
n=0
for seq in "$FP"/cold_topomaps/*/*/; do
  building=$(basename "$(dirname "$seq")")
  name=$(basename "$seq")
  floor=${name%%_*}
  n=$((n + 1))
  echo "[$n] $building $name" >&2
  "$BIN" bench places --world "$FP/cold/$building/$floor/map.yaml" \
    --labels "$FP/cold/$building/$floor/labels.json" --topomap "$seq/nodes.dat" \
    ${CONFIG[@]+"${CONFIG[@]}"} --json --png "$OUT/${building}_$name.png" \
    > "$OUT/${building}_$name.json"
done
python3 - "$OUT" <<'PY'
import glob, json, sys
TUNING = ("Freiburg_seq1_", "Saarbrucken_seq1_")
rows = {"tuning": {}, "report": {}}
for path in sorted(glob.glob(sys.argv[1] + "/*.json")):
    name = path.split("/")[-1][:-5]
    split = "tuning" if name.startswith(TUNING) else "report"
    floor = "_".join(name.split("_")[:2])
    rows[split].setdefault(floor, []).append(json.load(open(path)))
def pooled(rs, num, den):
    d = sum(r[den] for r in rs)
    return sum((r[num] or 0) * r[den] for r in rs) / d if d else None
def f(v, fmt="{:.2f}"):
    return "-" if v is None else fmt.format(v)
for split in ("tuning", "report"):
    print(f"\n{split} split")
    print("| floor | sequences | nodes | room visits | places | boundary F1 (mean) | over-seg | under-seg | revisits | recognition precision | recall | detect p99 us | add place p50 / p99 us |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    allr = []
    for floor, rs in sorted(rows[split].items()):
        allr += rs
        print(f"| {floor} | {len(rs)} | {sum(r['nodes'] for r in rs)} | {sum(r['room_visits'] for r in rs)} | "
              f"{sum(r['places_detected'] for r in rs)} | {f(sum(r['boundary_f1'] for r in rs) / len(rs))} | "
              f"{f(sum(r['over_segmentation'] for r in rs) / len(rs))} | {f(sum(r['under_segmentation'] for r in rs) / len(rs))} | "
              f"{sum(r['revisits'] for r in rs)} | {f(pooled(rs, 'recognition_precision', 'recognized'))} | "
              f"{f(pooled(rs, 'recognition_recall', 'revisits'))} | {f(max(r['detect_us_p99'] for r in rs), '{:.1f}')} | "
              f"{f(sorted(r['add_place_us_p50'] for r in rs)[len(rs) // 2], '{:.1f}')} / {f(max(r['add_place_us_p99'] for r in rs), '{:.1f}')} |")
    if allr:
        print(f"| **all** | {len(allr)} | {sum(r['nodes'] for r in allr)} | {sum(r['room_visits'] for r in allr)} | "
              f"{sum(r['places_detected'] for r in allr)} | {f(sum(r['boundary_f1'] for r in allr) / len(allr))} | "
              f"{f(sum(r['over_segmentation'] for r in allr) / len(allr))} | {f(sum(r['under_segmentation'] for r in allr) / len(allr))} | "
              f"{sum(r['revisits'] for r in allr)} | {f(pooled(allr, 'recognition_precision', 'recognized'))} | "
              f"{f(pooled(allr, 'recognition_recall', 'revisits'))} | {f(max(r['detect_us_p99'] for r in allr), '{:.1f}')} | "
              f"- / {f(max(r['add_place_us_p99'] for r in allr), '{:.1f}')} |")
PY
