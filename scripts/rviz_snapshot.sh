#!/usr/bin/env bash
# rviz_snapshot.sh [OUT.png] [SECONDS]: a screenshot of Debian's RViz with the project's own
# config/rviz/toponav.rviz during `sim --ros --mission explore` of the built-in world, under
# Xvfb, for the docs (docs/rviz_explore.png). Needs rviz, xvfb, x11-apps (xwd) and imagemagick
# (apt install rviz xvfb x11-apps imagemagick); not part of the tests (tests/cli/ros_tf.sh checks
# with tf2 that every display's frame resolves). The picture is taken SECONDS (40) into the run.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/rviz_explore.png}"
wait_s="${2:-40}"
bin=build/toponav
work=$(mktemp -d)
. scripts/ros_env.sh
private_ros "$work"
display=":$((90 + RANDOM % 9))"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done; }
trap cleanup EXIT
Xvfb "$display" -screen 0 1280x800x24 > "$work/xvfb.log" 2>&1 &
pids+=($!)
start_master
pids+=("$master_pid")
sleep 2
"$bin" sim --config config/kobuki.yaml --world config/worlds/two_rooms.yaml --mission explore \
  --ros --speed 1 --duration-s $((wait_s + 20)) --out "$work/explore" > "$work/sim.log" 2>&1 &
pids+=($!)
DISPLAY="$display" LIBGL_ALWAYS_SOFTWARE=1 rviz -d config/rviz/toponav.rviz > "$work/rviz.log" 2>&1 &
pids+=($!)
echo "rviz_snapshot: exploring for ${wait_s} s with RViz open on $display ..." >&2
sleep "$wait_s"
xwd -root -silent -display "$display" | /usr/bin/convert xwd:- png:"$out"
echo "wrote $out" >&2
