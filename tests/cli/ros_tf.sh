#!/bin/sh
# ros_tf.sh TOPONAV SOURCE_DIR OUT: what RViz needs to draw every display of
# config/rviz/toponav.rviz (fixed frame `map`), checked with a tf2 listener (tests/ros/tf_check.py,
# Debian's python3-tf2-ros) against a private ROS master: the frame of every published topic must
# resolve to `map` during an explore run (map -> odom is the identity there: the explored map's
# frame is the odom frame at the start) and during a map run (map -> odom from localization);
# /tf_static reaches the lasers' frames.
set -eu
bin=$1 src=$2 out=$3
rm -rf "$out"
. "$src/scripts/ros_env.sh"
private_ros "$out"
master_pid="" sim_pid=""
cleanup() {
  [ -n "$sim_pid" ] && kill "$sim_pid" 2> /dev/null || true
  [ -n "$master_pid" ] && kill "$master_pid" 2> /dev/null || true
}
trap cleanup EXIT
fail() {
  echo "ros_tf.sh: $1" >&2
  for f in "$out"/*.log "$out"/*.json; do [ -f "$f" ] && { echo "--- $f" >&2; tail -20 "$f" >&2; }; done
  exit 1
}
cfg="$src/config/kobuki.yaml"
world="$src/config/worlds/two_rooms.yaml"
check="/usr/bin/python3 $src/tests/ros/tf_check.py"
start_master
topics="/scan /scan_front /scan_rear /odom /toponav/route /map"

# 1. Exploring: the map grows in the frame `map`, the robot in `odom` under it.
timeout 90 "$bin" sim --config "$cfg" --world "$world" --mission explore --save-map "$out/map.tpm" \
  --ros --speed 2 --duration-s 40 --record --out "$out/explore" > "$out/explore.log" 2>&1 &
sim_pid=$!
timeout 60 $check $topics --timeout-s 30 > "$out/explore_tf.json" 2> "$out/explore_tf.log" \
  || fail "a topic's frame does not reach map while exploring: $(cat "$out/explore_tf.json")"
wait "$sim_pid" || true  # cut by its 40 s: time_limit, exit 1
sim_pid=""
test -s "$out/map.tpm" || fail "no map saved"

# 2. On the map: map -> odom from the localization, the map pose in `map`.
timeout 90 "$bin" sim --config "$cfg" --world "$world" --map "$out/map.tpm" --map-start 0,0,0 \
  --route-to 3.5,1.8,0 --ros --speed 2 --duration-s 40 --out "$out/route" > "$out/route.log" 2>&1 &
sim_pid=$!
timeout 60 $check $topics /toponav/map_pose --timeout-s 30 > "$out/route_tf.json" \
  2> "$out/route_tf.log" || fail "a topic's frame does not reach map on the map: $(cat "$out/route_tf.json")"
wait "$sim_pid" || true
sim_pid=""
echo "ros_tf: every topic's frame resolves to map, exploring and on the map"
