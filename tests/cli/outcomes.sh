#!/bin/bash
# outcomes.sh TOPONAV SOURCE_DIR OUT: runs tell the truth (issue 35). Every case a user met:
# a route cut by its time limit, a map run whose localization never fuses, labels of another
# floor, two runs into one folder, a folder holding an earlier run, goals reported in the frame
# they were given in, and the command line's own help, version and typo hints.
set -eu
bin=$1 src=$2 out=$3
rm -rf "$out"
mkdir -p "$out"
cd "$out"
cfg="$src/config/kobuki.yaml"
world="$src/config/worlds/two_rooms.yaml"
last() { tail -n 1 "$1"; }
field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2], {'d': d}))" "$@"; }
"$bin" sim --config "$cfg" --world "$world" --mission explore --save-map map.tpm --out explore > explore.log

# 1. A route cut by the time limit: exit 1, and the last line says the limit ended it.
rc=0
"$bin" sim --config "$cfg" --world "$world" --map map.tpm --map-start 0,0,0 --route-to 3.5,1.8,0 \
  --duration-s 10 --out cut > cut.log 2>&1 || rc=$?
test "$rc" -eq 1
last cut.log | grep -q "^outcome: time_limit (exit 1): the time limit (10 s) came with 1 of 1 goals not reached"
test "$(field cut/summary.json 'd["outcome"]')" = time_limit
# The goal in the frame it was given in, beside the world's; where the map and the robot are.
test "$(field cut/summary.json 'd["route"]["route_to_map"]')" = "[3.5, 1.8, 0.0]"
test "$(field cut/summary.json 'd["coordinate_frames"]["map_in_world"][:2]')" = "[5.025, 3.0250000000000004]"
grep -q "^start (5.025 m, 3.025 m, 0.000 rad) in the world" cut.log
grep -q "the map's frame sits at (5.025 m, 3.025 m, 0.000 rad) in the world" cut.log
# With time enough it arrives: exit 0.
"$bin" sim --config "$cfg" --world "$world" --map map.tpm --map-start 0,0,0 --route-to 3.5,1.8,0 \
  --duration-s 60 --out whole > whole.log 2>&1
last whole.log | grep -q "^outcome: completed (exit 0): every goal arrived (1/1)"

# 2. The robot is not where --map-start says: no fix ever fuses; the run ends instead of driving
# blind, not_localized.
rc=0
"$bin" sim --config "$cfg" --world "$world" --map map.tpm --map-start 0,0,0 --start 1,1,0 \
  --route-to 3.5,1.8,0 --duration-s 120 --out blind > blind.log 2>&1 || rc=$?
test "$rc" -eq 1
last blind.log | grep -q "^outcome: not_localized (exit 1): no camera or laser fix fused in the first 20 s"
python3 -c "import json,sys; sys.exit(0 if json.load(open('blind/summary.json'))['duration_s'] < 30 else 1)"

# 3. Labels of another floor: bad input, naming the file.
printf '{"rooms": {"far": {"outline": [[[100,100,0],[101,100,0]],[[101,100,0],[101,101,0]],[[101,101,0],[100,100,0]]]}}}' > far.json
rc=0
"$bin" sim --world "$world" --labels far.json --duration-s 1 --out far > far.log 2>&1 || rc=$?
test "$rc" -eq 2
grep -q "far.json: its 1 rooms cover none of the free space of" far.log

# 4. Two runs into one folder: the second is refused, naming the first; a folder holding an
# earlier run's outputs is refused until --overwrite, which clears them.
"$bin" sim --config "$cfg" --speed 1 --duration-s 6 --record --out shared > first.log 2>&1 &
first=$!
for _ in $(seq 1 50); do [ -e shared/.toponav.lock ] && break; sleep 0.1; done
rc=0
"$bin" sim --duration-s 1 --out shared > second.log 2>&1 || rc=$?
test "$rc" -eq 2
grep -q "shared: in use by a run that has not ended (pid $first: .*toponav sim --config" second.log
wait "$first"
"$bin" replay shared/run.bag --verify | grep -q "every channel hash matches"  # not clobbered
rc=0
"$bin" sim --duration-s 1 --out shared > third.log 2>&1 || rc=$?
test "$rc" -eq 2
grep -q "shared: holds an earlier run's outputs (summary.json, run.bag, run.png" third.log
"$bin" sim --duration-s 1 --out shared --overwrite > fourth.log 2>&1
test ! -e shared/run.bag  # the earlier run's log is gone with it: no mismatched leftovers
test "$(field shared/summary.json 'd["duration_s"]')" = 1.0

# 5. The emulator: one per folder, and it prints the config lines to use.
("$bin" emulate --dir emu --duration-s 3 > emu1.log 2>&1 &)
for _ in $(seq 1 50); do [ -e emu/laser_rear ] && break; sleep 0.1; done
grep -q "^  base: {port: emu/kobuki}" emu1.log
rc=0
"$bin" emulate --dir emu --duration-s 1 > emu2.log 2>&1 || rc=$?
test "$rc" -eq 2
grep -q "emu: in use by a run that has not ended" emu2.log

# 6. The command line: help, version, typos.
rc=0
"$bin" > bare.log 2>&1 || rc=$?
test "$rc" -eq 2 && grep -q "^Usage: toponav \[OPTIONS\] SUBCOMMAND" bare.log
"$bin" --version | grep -q "^toponav [0-9]*\.[0-9]*\.[0-9]*$"
rc=0
"$bin" simm > typo.log 2>&1 || rc=$?
test "$rc" -eq 2 && grep -q "did you mean 'sim' for 'simm'?" typo.log
rc=0
"$bin" sim --recrod > typo2.log 2>&1 || rc=$?
test "$rc" -eq 2 && grep -q "did you mean '--record' for '--recrod'?" typo2.log
"$bin" sim --help | grep -q "130 SIGINT, 143 SIGTERM, 129 SIGHUP"
echo "outcomes: every case behaved"
