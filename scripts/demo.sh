#!/usr/bin/env bash
# The main job: installs what is missing, builds, simulates the robot on the scripted drive,
# records the run, verifies its replay bit for bit, and prints where the outputs are.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
out="${1:-out/demo}"
./build/toponav check-config config/kobuki.yaml
./build/toponav sim --config config/kobuki.yaml --out "$out" --duration-s 120 --record
./build/toponav replay "$out/run.bag" --verify
echo
echo "outputs: $out/summary.json (statistics), $out/run.png (picture), $out/run.bag (ROS 1 bag:"
echo "open it in Foxglove Studio, PlotJuggler or rqt_bag)"
