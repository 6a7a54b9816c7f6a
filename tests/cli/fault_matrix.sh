#!/bin/bash
# fault_matrix.sh TOPONAV OUT: faults of the laptop itself, for `sim` and for `run` over the
# emulated robot (`toponav emulate`): a full disk at the start, mid-run and at the final write,
# the output folder removed mid-run, a read-only folder, SIGINT, SIGTERM and SIGHUP, and a device
# unplugged while the disk is full. Every case must end with its own exit code and outcome, never
# with an abort or a core dump; every robot run must leave the base commanded to zero; the
# previous map must stay loadable; every log left behind must replay (bit for bit when whole, up
# to its last complete chunk when cut). The disks are small tmpfs mounts: the test needs root
# (CI runs as root) and exits 77 (skipped) where mounting is not allowed.
# Prints one line per case: "sim|run CASE exit N outcome O".
set -u
bin=$(realpath "$1") out=$2
rm -rf "$out"
mkdir -p "$out"
out=$(realpath "$out")
cd "$out"
mounts=()
cleanup() { for m in "${mounts[@]}"; do umount "$m" 2> /dev/null; done; }
trap cleanup EXIT
disk() {  # disk NAME SIZE [ro]: a tmpfs at $out/NAME
  mkdir -p "$1"
  mount -t tmpfs -o "size=$2${3:+,ro}" tmpfs "$1" 2> /dev/null || return 1
  mounts+=("$out/$1")
}
if ! disk probe 1m; then
  echo "SKIP: cannot mount a tmpfs here (needs root); the fault matrix did not run"
  exit 77
fi
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
outcome() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['outcome'])" "$1" 2> /dev/null || echo "-"; }
# check KIND CASE RC EXPECTED_RC SUMMARY EXPECTED_OUTCOME LOG
check() {
  local o
  o=$(outcome "$5")
  echo "$1 $2 exit $3 outcome $o"
  [ "$3" -eq "$4" ] || fail "$1 $2: exit $3, expected $4 ($(tail -n 3 "$7" | tr '\n' ' '))"
  [ "$o" = "$6" ] || fail "$1 $2: outcome $o, expected $6"
  case "$3" in 134 | 136 | 139) fail "$1 $2: crashed (exit $3)" ;; esac
  if grep -q "terminate called\|core dumped\|Aborted" "$7"; then fail "$1 $2: aborted"; fi
}
replays() {  # replays BAG whole|cut
  local rc=0
  "$bin" replay "$1" --verify > "$1.replay" 2>&1 || rc=$?
  if [ "$2" = whole ]; then
    grep -q "every channel hash matches" "$1.replay" || fail "$1 does not replay bit for bit"
  else
    [ "$rc" -eq 2 ] && grep -q "frames verified before it" "$1.replay" || fail "$1: not read up to its cut"
  fi
}
printf 'nav: {controller: scripted}\n' > scripted.yaml
printf 'nav: {controller: scripted}\nrecord: {keep_free_mb: 1, log_kb_per_s: 0}\n' > floor.yaml
# A previous map, for the final-write cases: it must survive a failed save.
"$bin" sim --mission explore --save-map prev.tpm --out prev_explore > prev.log 2>&1 || fail "no previous map"
prev_size=$(stat -c %s prev.tpm)
small_map_disk() {  # a disk holding the previous map with no room for a new one
  disk "$1" 64k && cp prev.tpm "$1/m.tpm" && (dd if=/dev/zero of="$1/filler" bs=1k 2> /dev/null || true)
}

# ---- sim ----
disk s_start 4m
rc=0; "$bin" sim --config scripted.yaml --duration-s 20 --record --out s_start/run > s_start.log 2>&1 || rc=$?
check sim full_disk_at_start "$rc" 2 s_start/run/summary.json - s_start.log
grep -q "cannot record: .* MB free, the log needs about" s_start.log || fail "sim full_disk_at_start: no reason given"
rc=0; "$bin" sim --config scripted.yaml --duration-s 20 --record --record-if-space --out s_start/ifspace > s_ifspace.log 2>&1 || rc=$?
check sim full_disk_at_start_record_if_space "$rc" 0 s_start/ifspace/summary.json completed s_ifspace.log
grep -q "not recording (--record-if-space)" s_ifspace.log || fail "sim --record-if-space: not said"

disk s_mid 3m
rc=0; "$bin" sim --config floor.yaml --duration-s 60 --record --out s_mid/run > s_mid.log 2>&1 || rc=$?
check sim full_disk_mid_run "$rc" 1 s_mid/run/summary.json log_failed s_mid.log
replays s_mid/run/run.bag whole  # stopped at the floor: a whole, shorter log

printf 'record: {keep_free_mb: 0, log_kb_per_s: 0}\n' > nofloor.yaml
disk s_nofloor 3m
rc=0; "$bin" sim --config nofloor.yaml --mission explore --record --out s_nofloor/run > s_nofloor.log 2>&1 || rc=$?
# Nothing kept free: the disk fills, the summary cannot be written, the outcome goes to stderr.
check sim full_disk_no_floor "$rc" 74 s_nofloor/run/summary.json - s_nofloor.log
grep -q "^outcome: log_failed (exit 74: summary.json not written)" s_nofloor.log || fail "sim full_disk_no_floor: outcome not on stdout/stderr"
replays s_nofloor/run/run.bag cut

small_map_disk s_final
rc=0; "$bin" sim --mission explore --save-map s_final/m.tpm --out s_final_run > s_final.log 2>&1 || rc=$?
check sim full_disk_at_final_write "$rc" 1 s_final_run/summary.json save_failed s_final.log
cmp -s s_final/m.tpm prev.tpm && "$bin" map info s_final/m.tpm > /dev/null || fail "sim: the previous map was lost"

rc=0; ("$bin" sim --config scripted.yaml --speed 2 --duration-s 20 --out s_gone/run > s_gone.log 2>&1) &
pid=$!; sleep 2; rm -rf s_gone; wait $pid; rc=$?
check sim output_folder_removed "$rc" 74 s_gone/run/summary.json - s_gone.log

disk s_ro 1m ro
rc=0; "$bin" sim --config scripted.yaml --duration-s 5 --out s_ro/run > s_ro.log 2>&1 || rc=$?
check sim read_only_folder "$rc" 2 s_ro/run/summary.json - s_ro.log
grep -q "s_ro/run: cannot create the output folder: Read-only file system" s_ro.log || fail "sim read_only_folder: not named"

# signalled KIND SIG OUT COMMAND...: COMMAND (recording into OUT) stopped by SIG after 2 s must
# end with the signal's exit code and outcome, and its log must replay bit for bit.
signalled() {
  local kind=$1 sig=$2 dir=$3 want o pid rc
  shift 3
  case $sig in INT) want=130 o=interrupted ;; TERM) want=143 o=terminated ;; HUP) want=129 o=terminated ;; esac
  "$@" --record --out "$dir" > "$dir.log" 2>&1 &
  pid=$!; sleep 2; kill -s "$sig" $pid; wait $pid; rc=$?
  check "$kind" "SIG$sig" "$rc" "$want" "$dir/summary.json" "$o" "$dir.log"
  replays "$dir/run.bag" whole
}
for sig in INT TERM HUP; do
  signalled sim "$sig" "s_$sig" "$bin" sim --config scripted.yaml --speed 1 --duration-s 60
done

# ---- run, over the emulated robot ----
printf 'devices:\n  base: {port: emu/kobuki}\n  laser_front: {port: emu/laser_front}\n  laser_rear: {port: emu/laser_rear}\n  camera: {enabled: false}\n' > robot.yaml
cp robot.yaml robot_floor.yaml
printf 'record: {keep_free_mb: 1, log_kb_per_s: 0}\n' >> robot_floor.yaml
emu() {  # emu SECONDS LOG: the emulated robot in the background
  "$bin" emulate --dir emu --duration-s "$1" > "$2" 2>&1 &
  emu_pid=$!
  for _ in $(seq 1 50); do [ -e emu/laser_rear ] && break; sleep 0.1; done
}
stopped() {  # the emulator's last command must be zero
  wait "$emu_pid"
  grep -q "last command v 0 m/s, w 0 rad/s" "$1" || fail "run $2: the base was not commanded to zero ($(tail -n 1 "$1"))"
}

disk r_start 4m
emu 6 r_start.emu
rc=0; "$bin" run --config robot.yaml --duration-s 2 --record --out r_start/run > r_start.log 2>&1 || rc=$?
check run full_disk_at_start "$rc" 2 r_start/run/summary.json - r_start.log
rc=0; "$bin" run --config robot.yaml --duration-s 2 --record --record-if-space --out r_start/ifspace > r_ifspace.log 2>&1 || rc=$?
check run full_disk_at_start_record_if_space "$rc" 0 r_start/ifspace/summary.json completed r_ifspace.log
stopped r_start.emu full_disk_at_start

disk r_mid 1300k
emu 10 r_mid.emu
rc=0; "$bin" run --config robot_floor.yaml --duration-s 8 --record --out r_mid/run > r_mid.log 2>&1 || rc=$?
check run full_disk_mid_run "$rc" 1 r_mid/run/summary.json log_failed r_mid.log
replays r_mid/run/run.bag whole
stopped r_mid.emu full_disk_mid_run

small_map_disk r_final
emu 10 r_final.emu
rc=0; "$bin" run --config robot.yaml --duration-s 6 --mission explore --save-map r_final/m.tpm --out r_final_run > r_final.log 2>&1 || rc=$?
check run full_disk_at_final_write "$rc" 1 r_final_run/summary.json time_limit r_final.log
grep -q '"outcome": "save_failed"' r_final_run/summary.json || fail "run full_disk_at_final_write: save_failed not listed"
cmp -s r_final/m.tpm prev.tpm && "$bin" map info r_final/m.tpm > /dev/null || fail "run: the previous map was lost"
stopped r_final.emu full_disk_at_final_write

emu 10 r_gone.emu
("$bin" run --config robot.yaml --duration-s 6 --out r_gone/run > r_gone.log 2>&1) &
pid=$!; sleep 2; rm -rf r_gone; wait $pid; rc=$?
check run output_folder_removed "$rc" 74 r_gone/run/summary.json - r_gone.log
stopped r_gone.emu output_folder_removed

disk r_ro 1m ro
rc=0; "$bin" run --config robot.yaml --duration-s 2 --out r_ro/run > r_ro.log 2>&1 || rc=$?
check run read_only_folder "$rc" 2 r_ro/run/summary.json - r_ro.log

for sig in INT TERM HUP; do
  emu 6 "r_$sig.emu"
  signalled run "$sig" "r_$sig" "$bin" run --config robot.yaml
  stopped "r_$sig.emu" "SIG$sig"
done

disk r_unplug 1200k
emu 3 r_unplug.emu
rc=0; "$bin" run --config robot_floor.yaml --duration-s 7 --record --out r_unplug/run > r_unplug.log 2>&1 || rc=$?
check run device_unplugged_disk_full "$rc" 1 r_unplug/run/summary.json device_lost r_unplug.log
replays r_unplug/run/run.bag whole
stopped r_unplug.emu device_unplugged_disk_full

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "fault matrix: every case ended with its exit code and outcome"
