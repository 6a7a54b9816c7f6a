#!/usr/bin/env bash
# The thesis's localization protocol on maps the robot explored (docs/benchmarks/localization.md,
# "Localization on explored maps"): explore each world from nothing with config/kobuki.yaml,
# save its map, then `bench loc --map` on the map's nodes (test poses along its edges). Tuning
# set: the built-in world; report set: the Explore-Bench blueprints. Prints one row per world.
# Usage: scripts/bench_loc_maps.sh [OUT]  (TOPONAV_BIN: another binary, e.g. a copy)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bench_loc_maps}"
bin=${TOPONAV_BIN:-build/toponav}
source scripts/mission_worlds.sh
mkdir -p "$out"
printf '| set | world | nodes | map node error (m) | test poses | camera local (m) | laser ok | laser mean (m / rad) | PCL ICP mean (m / rad) | fused mean (m / rad) | laser p50 (ms) | ICP p50 (ms) |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|---|\n'
for w in "${mission_worlds[@]}"; do
  name=$(basename "$w" .yaml)
  d="$out/$name"
  echo "exploring $name ..." >&2
  rm -rf "$d"  # a run refuses a folder holding an earlier run's outputs
  "$bin" sim --config config/kobuki.yaml --world "$w" --mission explore --save-map "$d/map.tpm" \
    --out "$d/explore" > "$d.explore.log" 2>&1 || true  # time_limit is an outcome: in its summary
  "$bin" bench loc --world "$w" --map "$d/map.tpm" --json 2> /dev/null > "$d/loc.json"
  set=report
  [ "$name" = two_rooms ] && set=tuning
  python3 - "$d/loc.json" "$set" "$name" "$d/explore/summary.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
# The map's own error: its nodes against the truth where they were recorded (the explore run's).
node_err = json.load(open(sys.argv[4]))["exploration"]["node_error_m_mean"]
c, l, p, f, st = d["camera"], d["laser"], d["pcl_icp"], d["fused"], d["stages"]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {d['nodes']} | {node_err:.3f} | {d['test_poses']} | "
      f"{c['local_interpolation_error_m_mean']:.3f} | {l['ok_rate']:.2f} | "
      f"{l['error_m_mean']:.4f} / {l['error_rad_mean']:.4f} | "
      f"{p['error_m_mean']:.4f} / {p['error_rad_mean']:.4f} | "
      f"{f['error_m_mean']:.4f} / {f['error_rad_mean']:.4f} | "
      f"{st['laser_correction']['cpu_us_p50'] / 1000:.2f} | {st['pcl_icp']['cpu_us_p50'] / 1000:.1f} |")
PY
done
