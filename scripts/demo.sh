#!/usr/bin/env bash
# The main job: installs what is missing, builds, simulates the Kobuki in the built-in world
# (two rooms and a corridor): the reactive navigator (thesis chapter 2) drives the goal poses of
# config/scenarios/demo.yaml while laser and camera localization, fused by the EKF (chapter 4),
# track it against reference nodes surveyed along the tour. It records the run, verifies its
# replay bit for bit, prints the navigation and localization figures and says where the
# outputs are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out="${1:-out/demo}"
./build/toponav check-config config/kobuki.yaml
./build/toponav sim --config config/kobuki.yaml --scenario config/scenarios/demo.yaml \
  --out "$out" --record
./build/toponav replay "$out/run.bag" --verify
python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
n = s.get("navigation", {})
goals = n.get("goals", [])
ok = sum(g["outcome"] == "arrived" for g in goals)
if goals:
    h = sum(g["heading_error_rad"] for g in goals if g["outcome"] == "arrived") / max(1, ok)
    print(f"navigation: {ok}/{len(goals)} goals in {n['time_s']:.1f} s, path {n['path_length_m']:.1f} m,"
          f" mean arrival heading error {h:.3f} rad, collisions {s['collisions']}")
# The real-time budgets: say every overrun and missed frame the run saw.
late = [t for t in s.get("tasks", []) if t.get("overruns", 0) > 0]
for t in late:
    print(f"budget: {t['name']} overran {t['overruns']} of {t['releases']} releases"
          f" (cpu p99 {t['cpu_us_p99']:.0f} us, max {t['cpu_us_max']:.0f} us, budget {t['budget_us']} us)")
if s.get("missed_frames", 0) > 0:
    print(f"budget: {s['missed_frames']} missed frames")
if not late and s.get("missed_frames", 0) == 0:
    print("budget: no overrun, no missed frame")
l = s.get("localization")
if l:
    print(f"localization: map-pose error mean {l['error_m_mean']:.3f} m / {l['error_rad_mean']:.4f} rad"
          f" (max {l['error_m_max']:.3f} m), {l['fused']} fixes fused, {l['gated']} gated")
PY
echo
echo "outputs: $out/summary.json (statistics), $out/run.png (map, track, laser, disks, goals),"
echo "         $out/panorama.png (the camera's last panorama),"
echo "         $out/run.bag (ROS 1 bag: open it in Foxglove Studio, PlotJuggler or rqt_bag)"
