#!/bin/sh
# hil_mission.sh TOPONAV OUT: hardware in the loop, in real time. `toponav run` against
# `toponav emulate` (the simulated Kobuki and two URG-04LX behind pseudo-terminals): first with
# no mission (the base must not move; its overrunning laser row replays), then devices that vanish mid-run, then a mission that explores the emulated room and saves
# the map, then a run that localizes on that map and is routed to a goal. Every run replays bit
# for bit; the emulator's ground truth says where the robot really ended.
set -eu
bin=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
cd "$out"
# On a failure, show what every run printed: a real-time test is hard to reproduce.
trap 'rc=$?; if [ $rc -ne 0 ]; then for f in *.log; do echo "== $f"; tail -n 30 "$f"; done; fi' EXIT
printf 'devices:\n  base: {port: emu/kobuki}\n  laser_front: {port: emu/laser_front}\n  laser_rear: {port: emu/laser_rear}\n  camera: {enabled: false}\nlocalization: {enabled: true}\n' > robot.yaml
truth() {  # the emulator's final ground truth: "X Y"
  sed -n 's/^emulator done: truth x \([-0-9.e]*\) m, y \([-0-9.e]*\) m.*/\1 \2/p' "$1"
}
ready() {  # waits (up to 10 s, a loaded machine) until the emulator's links are plugged
  for _ in $(seq 1 100); do grep -q "^emulating the robot" "$1" 2>/dev/null && return 0; sleep 0.1; done
  echo "emulator not ready: $1"; return 1
}
# 1. No mission: the robot holds still.
("$bin" emulate --dir emu --duration-s 6 > emu0.log 2>&1 &)
ready emu0.log
# A 1 us budget with skip_next on the laser row makes it overrun whenever it reads or decodes
# (two pseudo-terminal reads, a 682-ray scan at 10 Hz: microseconds of wall time on any machine,
# which the robot's meter charges), and the release after each overrun is skipped: the irregular
# schedule the executive ran on the real clock must replay bit for bit. (A hold step of the drive
# row takes well under 1 us, so on a fast machine it never overran: not a test of anything.)
sed 's/^localization: .*/tasks: {laser: {budget_us: 1, overload: skip_next}}/' robot.yaml > overrun.yaml
"$bin" run --config overrun.yaml --duration-s 3 --out hold --record > hold.log 2>&1
grep -q "no mission: holding the base still" hold.log
python3 -c "import json, sys; t = [t for t in json.load(open('hold/summary.json'))['tasks'] if t['name'] == 'laser'][0]; print('laser: overruns', t['overruns'], 'skips', t['skips']); sys.exit(0 if t['overruns'] >= 10 and t['overruns'] - 1 <= t['skips'] <= t['overruns'] else 1)"
"$bin" replay hold/run.bag --verify > replay_hold.log 2>&1 || true
grep -q "every channel hash matches" replay_hold.log
sleep 3
test "$(truth emu0.log)" = "0 0"
# 1b. The devices vanish mid-run (the emulator ends first): run says so at once and at the end.
("$bin" emulate --dir emu --duration-s 3 > emu_gone.log 2>&1 &)
ready emu_gone.log
rc=0
"$bin" run --config robot.yaml --duration-s 5 --out gone > gone.log 2>&1 || rc=$?
test "$rc" -eq 1  # it ran, and its devices were lost: outcome device_lost
grep -q "^outcome: device_lost (exit 1): base: lost 1 time(s)" gone.log
grep -q "base: lost at frame" gone.log
grep -q "laser_front: lost 1 time(s) during the run, not connected at its end" gone.log
grep -q "^wrote gone/summary.json, gone/run.png" gone.log
python3 -c "import json, sys; d = json.load(open('gone/summary.json'))['devices']; sys.exit(0 if d['base']['losses'] == 1 else 1)"
# 2. Explore and save the map.
("$bin" emulate --dir emu --duration-s 44 > emu1.log 2>&1 &)
ready emu1.log
rc=0
"$bin" run --config robot.yaml --duration-s 40 --mission explore --save-map map.tpm --record \
  --out explore > explore.log 2>&1 || rc=$?
grep -q "^map map.tpm: " explore.log
# The exploration ends on its own (0), or the 40 s limit cuts it, and the run says so (1).
if [ "$rc" -eq 0 ]; then grep -q "^outcome: completed (exit 0): the exploration ended" explore.log
else test "$rc" -eq 1 && grep -q "^outcome: time_limit (exit 1)" explore.log; fi
"$bin" map info map.tpm > info.txt
# The robot's own account of the exploration (no truth): how it ended, its nodes, what its map saw.
grep -q "^exploration (vantage): .*finished: .*, [0-9]* nodes, its map's scans saw [0-9]* m2" explore.log
python3 -c "import json, sys; e = json.load(open('explore/summary.json'))['exploration']; sys.exit(0 if e['nodes'] >= 1 and e['map_seen_area_m2'] > 1.0 and e['end'] != '' else 1)"
sleep 4
# 3. On the map, routed to (2, -2) from where the mission started (given: the emulated room is an
# empty square, which a global start would rightly reject as ambiguous).
rc=0
("$bin" emulate --dir emu --duration-s 34 > emu2.log 2>&1 &)
ready emu2.log
"$bin" run --config robot.yaml --duration-s 30 --map map.tpm --map-start 0,0,0 \
  --route-to 2.0,-2.0,0.0 --record \
  --out route > route.log 2>&1 || rc=$?
# It arrives (below, by the emulator's truth) but on odometry alone: from the middle of the empty
# 12 m room the URG-04LX (5.6 m) sees no wall to match, so the map run is not localized, and says
# so (exit 1) instead of reporting a success it cannot know.
test "$rc" -eq 1
grep -q "^outcome: not_localized (exit 1): the localization never fused" route.log
# The run ends 1 s after its route did; the emulator goes on to its 34 s.
for _ in $(seq 1 40); do grep -q "^emulator done" emu2.log && break; sleep 1; done
t=$(truth emu2.log)
grep -q "last command v 0 m/s, w 0 rad/s" emu2.log  # the base was stopped at the end
test -n "$t"
echo "$t" | awk '{ d = sqrt(($1 - 2.0)^2 + ($2 + 2.0)^2); if (d > 0.3) { print "ended " d " m from the goal"; exit 1 } }'
for r in explore route; do
  "$bin" replay "$r/run.bag" --verify > "replay_$r.log" 2>&1 || true
  grep -q "every channel hash matches" "replay_$r.log"
done
