#!/usr/bin/env bash
# The main job: installs what is missing, builds, simulates the Kobuki in the built-in world
# (two rooms and a corridor) on the scripted tour of config/scenarios/demo.yaml, records the
# run, verifies its replay bit for bit, and says where the outputs are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out="${1:-out/demo}"
./build/toponav check-config config/kobuki.yaml
./build/toponav sim --config config/kobuki.yaml --scenario config/scenarios/demo.yaml \
  --out "$out" --record
./build/toponav replay "$out/run.bag" --verify
echo
echo "outputs: $out/summary.json (statistics), $out/run.png (map, track, laser points),"
echo "         $out/panorama.png (the camera's last panorama),"
echo "         $out/run.bag (ROS 1 bag: open it in Foxglove Studio, PlotJuggler or rqt_bag)"
