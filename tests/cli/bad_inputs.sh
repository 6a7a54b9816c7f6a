#!/usr/bin/env bash
# Every subcommand against every class of bad input (docs/bad_inputs.md): each must exit 2 with
# a message on stderr that names the file (or the option), never die on a signal. Usage:
#   bad_inputs.sh TOPONAV_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
total=0

# expect2 NAME NEEDLE CMD...: exit code 2 and NEEDLE in stderr.
expect2() {
  local name="$1" needle="$2"
  shift 2
  total=$((total + 1))
  "$@" > out.txt 2> err.txt < /dev/null
  local rc=$?
  if [ "$rc" -ne 2 ] || ! grep -qF -- "$needle" err.txt; then
    failures=$((failures + 1))
    echo "FAIL $name: exit $rc (want 2), stderr: $(head -c 300 err.txt | tr '\n' ' ')"
  fi
}

# The classes of bad file.
mkdir dir.yaml dir.gr dir.bag dir.log dir.bin
: > empty.yaml
: > empty.gr
: > empty.bag
: > empty.log
: > empty.bin
head -c 4096 /dev/urandom > random.yaml
cp random.yaml random.gr
cp random.yaml random.bag
cp random.yaml random.log
cp random.yaml random.map
cp random.yaml random.world
printf 'robot:\n  max_speed_mps: fast\n' > wrong_type.yaml
printf '#\000\377' > nul.yaml  # random bytes read as an empty config before: the parser stopped at NUL
printf 'robot:\n  max_speed_mps: .nan\n' > nan.yaml
printf 'executive:\n  frame_ms: 1e400\n' > huge.yaml
printf 'nav:\n  guide_cell_m: inf\n' > guide_inf.yaml
printf 'nav:\n  guide_size_m: 400\n  guide_cell_m: 0.05\n' > guide_huge.yaml
printf 'localization:\n  ekf_q_yaw_per_rad: .nan\n' > ekf_nan.yaml
printf 'explore:\n  method: spiral\n' > explore_method.yaml
printf 'explore:\n  tau_s_m: 1.0\n  tau_p_m: 1.5\n' > explore_tau_p.yaml
printf 'explore:\n  eps_minus_deg: 80\n  eps_plus_deg: 10\n' > explore_eps.yaml
printf 'explore:\n  grid_size_m: 400\n  grid_cell_m: 0.02\n' > explore_grid_huge.yaml
printf 'explore:\n  tau_max_m: .inf\n' > explore_inf.yaml
printf 'image: x.pgm\nresolution: 0.05\norigin: [0.0, 0.0]\n' > origin2.yaml
printf 'image: x.pgm\nresolution: fine\norigin: [0.0, 0.0, 0.0]\n' > resolution_word.yaml
printf 'world: nowhere.yaml\nstart: {x: 1, y: 1}\n' > missing_world.yaml
cp random.yaml random_image.png
printf 'image: random_image.png\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n' > bad_png.yaml
printf 'p sp 2 1\na 1 2 99999999999999999999\n' > huge_cost.gr
printf 'p sp 2 1\na 1 2 3.5\n' > fraction_cost.gr
printf 'p sp 2 1\na 1 2\n' > truncated.gr
printf 'devices:\n  base: {port: /dev/null}\n  camera: {enabled: false}\n' > devnull_port.yaml
printf 'devices:\n  base: {port: %s/no_such_port}\n  camera: {enabled: false}\n' "$work" > missing_port.yaml
"$bin" sim --out rec --duration-s 1 --record > /dev/null 2>&1
head -c 3000 rec/run.bag > truncated.bag

for f in missing.yaml dir.yaml random.yaml wrong_type.yaml nan.yaml huge.yaml guide_inf.yaml \
  guide_huge.yaml ekf_nan.yaml nul.yaml; do
  expect2 "check-config $f" "$f" "$bin" check-config "$f"
  expect2 "bench ekf --config $f" "$f" "$bin" bench ekf --config "$f" --bag "$src/../shared/data/ekf_odom_imu_bags/robot_localization_test2_jackal.bag"
  expect2 "sim --config $f" "$f" "$bin" sim --config "$f" --out o --duration-s 1
  expect2 "run --config $f" "$f" "$bin" run --config "$f" --duration-s 1 --out o
done
for f in missing.yaml dir.yaml random.yaml missing_world.yaml nul.yaml; do
  expect2 "sim --scenario $f" "$f" "$bin" sim --scenario "$f" --out o
  expect2 "emulate --scenario $f" "$f" "$bin" emulate --scenario "$f" --dir emu --duration-s 1
  expect2 "bench nav --scenario $f" "$f" "$bin" bench nav --scenario "$f" --out o
  expect2 "bench loc --scenario $f" "$f" "$bin" bench loc --scenario "$f"
  expect2 "check-config --scenario $f" "$f" "$bin" check-config "$src/config/kobuki.yaml" --scenario "$f"
done
for f in missing.yaml dir.yaml empty.yaml random.yaml nul.yaml origin2.yaml resolution_word.yaml bad_png.yaml random.map random.world; do
  expect2 "sim --world $f" "$f" "$bin" sim --world "$f" --out o --duration-s 1
done
for d in 1e12 inf nan -1 0 abc; do
  expect2 "sim --duration-s $d" "duration" "$bin" sim --out o --duration-s "$d"
  expect2 "sim --speed $d" "speed" "$bin" sim --out o --duration-s 1 --speed "$d"
  expect2 "replay --speed $d" "speed" "$bin" replay rec/run.bag --speed "$d"
  expect2 "bench hier --factor $d" "--factor" "$bin" bench hier --generate 200 --random 3 --factor "$d"
done
for d in 1e12 inf nan abc 5.9; do  # 5.9: in the empty room's wall
  expect2 "sim --start $d" "--start" "$bin" sim --out o --duration-s 1 --start "$d,0,0"
done
printf 'ros:\n  cmd_vel_timeout_s: .nan\n' > ros_nan.yaml
printf 'ros:\n  accept_cmd_vel: maybe\n' > ros_word.yaml
for f in ros_nan.yaml ros_word.yaml; do
  expect2 "check-config $f" "$f" "$bin" check-config "$f"
  expect2 "sim --config $f" "$f" "$bin" sim --config "$f" --out o --duration-s 1
done
for f in missing.bag dir.bag empty.bag random.bag; do
  expect2 "replay --ros $f" "$f" env ROS_MASTER_URI=http://127.0.0.1:1 "$bin" replay "$f" --ros
done
for f in missing.bag dir.bag empty.bag random.bag truncated.bag; do
  expect2 "replay $f" "$f" "$bin" replay "$f" --verify
  expect2 "bench ekf --bag $f" "$f" "$bin" bench ekf --bag "$f"
done
for f in missing.bin dir.bin empty.bin; do
  expect2 "decode kobuki $f" "$f" "$bin" decode kobuki "$f"
  expect2 "decode scip $f" "$f" "$bin" decode scip "$f"
done
for f in missing.gr dir.gr empty.gr random.gr huge_cost.gr fraction_cost.gr truncated.gr; do
  expect2 "route --gr $f" "$f" "$bin" route --gr "$f" --from 1 --to 2
  expect2 "bench hier --gr $f" "$f" "$bin" bench hier --gr "$f"
done
expect2 "bench hier --generate 0" "generate" "$bin" bench hier --generate 0
for f in missing.log dir.log empty.log random.log; do
  expect2 "bench scan-match --carmen $f" "$f" "$bin" bench scan-match --carmen "$f"
  expect2 "bench scan-match --breezyslam $f" "$f" "$bin" bench scan-match --breezyslam "$f"
done
expect2 "run with a port that is not a tty" "/dev/null" "$bin" run --config devnull_port.yaml --duration-s 1 --out o
expect2 "run with a missing port" "no_such_port" "$bin" run --config missing_port.yaml --duration-s 1 --out o
# A binary graph file must not echo raw bytes: the message is printable ASCII.
"$bin" route --gr random.gr --from 1 --to 2 2> err.txt > /dev/null
total=$((total + 1))
if LC_ALL=C grep -q '[^[:print:][:space:]]' err.txt; then
  failures=$((failures + 1))
  echo "FAIL route --gr random.gr: the message holds raw bytes"
fi

# Exploration: bad explore.* keys name the key; a start in a wall or off the map names it.
for k in explore_method:explore.method explore_tau_p:explore.tau_p_m explore_eps:explore.eps_minus_deg \
  explore_grid_huge:explore.grid_size_m explore_inf:explore.tau_max_m; do
  f="${k%%:*}.yaml" key="${k#*:}"
  expect2 "sim --mission explore --config $f" "$key" "$bin" sim --mission explore --config "$f" --duration-s 1 --out o
  expect2 "bench explore --config $f" "$f" "$bin" bench explore --world "$src/config/worlds/two_rooms.yaml" --config "$f" --out o
done
expect2 "bench explore with a start inside a wall" "inside an obstacle" "$bin" bench explore --world "$src/config/worlds/two_rooms.yaml" --start 5.0,1.0,0 --out o
expect2 "bench explore with a start off the map" "outside the world" "$bin" bench explore --world "$src/config/worlds/two_rooms.yaml" --start 50,1,0 --out o
expect2 "bench explore with a start that is not a number" "--start" "$bin" bench explore --world "$src/config/worlds/two_rooms.yaml" --start nan,1,0 --out o
expect2 "bench explore without a world" "--world" "$bin" bench explore --out o
for f in missing.yaml dir.yaml empty.yaml random.yaml; do
  expect2 "bench explore --world $f" "$f" "$bin" bench explore --world "$f" --out o
  # An empty config is the defaults (as for every command), so only the world must refuse it.
  [ "$f" = empty.yaml ] || expect2 "bench explore --config $f" "$f" "$bin" bench explore --world "$src/config/worlds/two_rooms.yaml" --config "$f" --out o
  expect2 "sim --mission explore --world $f" "$f" "$bin" sim --mission explore --world "$f" --duration-s 1 --out o
done
expect2 "bench explore --start inf" "--start" "$bin" bench explore --world "$src/config/worlds/two_rooms.yaml" --start inf,1,0 --out o
expect2 "bench explore with a bad world" "random.world" "$bin" bench explore --world random.world --out o
expect2 "sim --mission with an unknown mission" "--mission" "$bin" sim --mission wander --duration-s 1 --out o

# bench places: the floor map, the labels and the node sequence are each untrusted.
fp="$src/../shared/data/floorplans"
fw="$fp/cold/Freiburg/seq1/map.yaml"
fl="$fp/cold/Freiburg/seq1/labels.json"
fn="$fp/cold_topomaps/Freiburg/seq1_cloudy1/nodes.dat"
if [ -f "$fn" ]; then
  cp random.yaml random.json
  : > empty.json
  mkdir dir.json dir.dat
  cp random.yaml random.dat
  printf '{"rooms": {"1-CR-1": {"outline": [[[0, 0, 0], [4, 0, 0]], [[4, 0, 0], [4, 3, 0]], [[4, 3, 0], [1, 3, 0]]]}}}' > open_room.json
  printf '{"rooms": {"a": {"outline": [[[0,0,0],[4,0,0]],[[4,0,0],[4,3,0]],[[4,3,0],[0,3,0]],[[0,3,0],[0,0,0]]]}, "b": {"outline": [[[2,0,0],[6,0,0]],[[6,0,0],[6,3,0]],[[6,3,0],[2,3,0]],[[2,3,0],[2,0,0]]]}}}' > overlap.json
  mkdir -p seq && cp "$fn" seq/nodes.dat && printf '0 1-CR-1\n1 9-XX-1\n' > seq/rooms.dat
  for f in missing.json dir.json empty.json random.json; do
    expect2 "bench places --labels $f" "$f" "$bin" bench places --world "$fw" --labels "$f" --topomap "$fn"
  done
  for f in missing.dat dir.dat random.dat; do
    expect2 "bench places --topomap $f" "$f" "$bin" bench places --world "$fw" --labels "$fl" --topomap "$f"
  done
  for f in missing.yaml dir.yaml random.yaml; do
    expect2 "bench places --world $f" "$f" "$bin" bench places --world "$f" --labels "$fl" --topomap "$fn"
  done
  expect2 "bench places with an open room" "room '1-CR-1'" "$bin" bench places --world "$fw" --labels open_room.json --topomap "$fn"
  expect2 "bench places with overlapping rooms" "'a' and 'b' overlap" "$bin" bench places --world "$fw" --labels overlap.json --topomap "$fn"
  expect2 "bench places with an unknown room" "rooms.dat:2" "$bin" bench places --world "$fw" --labels "$fl" --topomap seq/nodes.dat
  expect2 "gen-graph --from-map without --labels" "--labels" "$bin" gen-graph --from-map "$fw" --out g
  expect2 "gen-graph --from-map with random labels" "random.json" "$bin" gen-graph --from-map "$fw" --labels random.json --out g
  expect2 "gen-graph --from-map with an open room" "room '1-CR-1'" "$bin" gen-graph --from-map "$fw" --labels open_room.json --out g
  expect2 "gen-graph --from-map with a random map" "random.yaml" "$bin" gen-graph --from-map random.yaml --labels "$fl" --out g
  expect2 "gen-graph --from-map --spacing-m 0" "spacing" "$bin" gen-graph --from-map "$fw" --labels "$fl" --spacing-m 0 --out g
  expect2 "bench places --frames-csv into a directory" "dir.json" "$bin" bench places --world "$fw" --labels "$fl" --topomap "$fn" --frames-csv dir.json
fi

# Map files (docs/map_format.md): a real one from a short explore mission, then damaged copies.
mkdir dir.tpm
cp random.yaml random.tpm
: > empty.tpm
"$bin" sim --world "$src/config/worlds/two_rooms.yaml" --mission explore --duration-s 20 \
  --save-map good.tpm --out explore_out > /dev/null 2>&1
if [ -s good.tpm ]; then
  head -c 100 good.tpm > truncated.tpm
  cp good.tpm version2.tpm
  printf '\002' | dd of=version2.tpm bs=1 seek=8 conv=notrunc 2> /dev/null
  cp good.tpm flipped.tpm
  printf 'Z' | dd of=flipped.tpm bs=1 seek=200 conv=notrunc 2> /dev/null
  for sub in info png; do
    expect2 "map $sub truncated" "truncated.tpm: byte offset" "$bin" map $sub truncated.tpm
    expect2 "map $sub version 2" "version 2, this build reads 1" "$bin" map $sub version2.tpm
    expect2 "map $sub flipped byte" "checksum mismatch" "$bin" map $sub flipped.tpm
  done
  expect2 "map export truncated" "truncated.tpm: byte offset" "$bin" map export truncated.tpm --pgm g
  for f in dir.yaml random.yaml missing.yaml; do
    expect2 "sim --map --goals $f" "$f" "$bin" sim --config "$src/config/kobuki.yaml" \
      --world "$src/config/worlds/two_rooms.yaml" --map good.tpm --goals "$f" --out o
  done
  expect2 "sim --map --route-to inf" "--route-to" "$bin" sim --config "$src/config/kobuki.yaml" \
    --world "$src/config/worlds/two_rooms.yaml" --map good.tpm --route-to inf,0,0 --out o
  expect2 "run --map --map-start nan" "--map-start" "$bin" run --config "$src/config/kobuki.yaml" \
    --map good.tpm --route-to 1,0,0 --map-start nan,0,0
  expect2 "map export into a missing folder" "no/such/g.pgm" "$bin" map export good.tpm --pgm no/such/g
else
  failures=$((failures + 1))
  echo "FAIL sim --mission explore --save-map good.tpm wrote no map"
fi
for f in random.tpm empty.tpm dir.tpm missing.tpm truncated.tpm flipped.tpm; do
  expect2 "map info $f" "$f" "$bin" map info "$f"
  expect2 "bench loc --map $f" "$f" "$bin" bench loc --scenario "$src/config/scenarios/demo.yaml" --map "$f"
done
expect2 "bench loc --map without a world" "--map M with --world W" "$bin" bench loc --map m.tpm
expect2 "bench loc --world without a map" "--map M with --world W" "$bin" bench loc \
  --world "$src/config/worlds/two_rooms.yaml"
# A* + DWA inline beside keyframe localization does not fit the frame: refused by both check-config
# and sim, naming the way out.
printf 'nav:\n  controller: astar-dwa\n  astar_on_worker: false\nlocalization:\n  enabled: true\n  keyframes: true\n' > astar_loc.yaml
expect2 "check-config astar-dwa inline with localization" "nav.astar_on_worker" \
  "$bin" check-config astar_loc.yaml --scenario "$src/config/scenarios/nav/place1_sparse1.yaml"
expect2 "sim astar-dwa inline with localization" "nav.astar_on_worker" \
  "$bin" sim --config astar_loc.yaml --scenario "$src/config/scenarios/nav/place1_sparse1.yaml" --out o
# The old routed scenario (a top-level route_to over nodes surveyed from ground truth) is refused.
printf 'world: %s\nroute_to: {x: 1, y: 1}\n' "$src/config/worlds/two_rooms.yaml" > old_route.yaml
expect2 "sim --scenario old_route.yaml" "old_route.yaml:2: key 'route_to' routes over a saved map" \
  "$bin" sim --scenario old_route.yaml --out o
expect2 "sim --save-map without --mission explore" "--save-map" "$bin" sim --save-map m.tpm --out o
# A scenario's mission block: the file, the line and the key.
w="$src/config/worlds/two_rooms.yaml"
printf 'world: %s\nmission: {kind: wander}\n' "$w" > mission_kind.yaml
expect2 "scenario mission.kind wander" "mission_kind.yaml:2: key 'mission.kind'" \
  "$bin" sim --scenario mission_kind.yaml --out o
printf 'world: %s\nmission: {kind: map, map: m.tpm}\n' "$w" > mission_nogoal.yaml
expect2 "scenario mission map without goals" "mission_nogoal.yaml:2: key 'mission'" \
  "$bin" sim --scenario mission_nogoal.yaml --out o
printf 'world: %s\nmission: {kind: explore, map: m.tpm}\n' "$w" > mission_mixed.yaml
expect2 "scenario mission explore with a map" "mission_mixed.yaml:2: key 'mission'" \
  "$bin" sim --scenario mission_mixed.yaml --out o
printf 'world: %s\nstart: {x: 5.0, y: 3.0}\nmission: {kind: map, map: no_such.tpm, route_to: {x: 1, y: 0}}\n' "$w" \
  > mission_missing.yaml
expect2 "scenario mission with a missing map" "no_such.tpm" \
  "$bin" sim --scenario mission_missing.yaml --out o
printf 'world: %s\nmission: {kind: map, map: m.tpm, route_to: {x: 1, y: zero}}\n' "$w" \
  > mission_pose.yaml
expect2 "scenario mission route_to not a number" "mission.route_to.y" \
  "$bin" sim --scenario mission_pose.yaml --out o

echo "bad_inputs: $((total - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
