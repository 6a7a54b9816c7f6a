#!/usr/bin/env bash
# The ROS bridge's figures (docs/benchmarks/ros.md), against a private master on a free
# port, with the tests' peer node (build/tests/ros_peer) as the subscriber. On the built-in world,
# a map explored from nothing, every run paced at the wall clock:
#   off / on   the same routed run (--route-to) without and with --ros, a peer subscribed to
#              everything: the executive's frame lateness either way; the latency from the
#              channel (queued by the frame) to the bridge's publish and to the subscriber's
#              callback, per topic (joined on the messages' stamps, CLOCK_MONOTONIC on both ends)
#   goal       N runs where the peer sends a goal: the time from its publish to the first
#              /toponav/route it receives
#   slow       a subscriber whose /scan callback takes 300 ms: how many scans it gets of those
#              sent, what the bridge dropped, and the frames' lateness meanwhile
# Usage: scripts/bench_ros.sh [OUT] [N]   (TOPONAV_BIN: another binary)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/bench_ros}"
goal_runs="${2:-5}"
bin=${TOPONAV_BIN:-build/toponav}
peer=${ROS_PEER_BIN:-build/tests/ros_peer}
cfg=config/kobuki.yaml
world=config/worlds/two_rooms.yaml
rm -rf "$out"
. scripts/ros_env.sh
private_ros "$out"
# Not niced (start_master's): the figures here are the master's and the bridge's own.
rosmaster --core -p "$port" > "$out/master.log" 2>&1 &
master=$!
trap 'kill $master 2> /dev/null || true' EXIT
"$bin" sim --config "$cfg" --world "$world" --mission explore --save-map "$out/map.tpm" \
  --out "$out/explore" > "$out/explore.log" 2>&1 || true  # time_limit is an outcome, not an error
echo "bench_ros: off" >&2
"$bin" sim --config "$cfg" --world "$world" --map "$out/map.tpm" --route-to 3.5,1.8,0 \
  --speed 1 --duration-s 30 --out "$out/off" > "$out/off.log" 2>&1 || true
echo "bench_ros: on" >&2
timeout 60 "$bin" sim --config "$cfg" --world "$world" --map "$out/map.tpm" --route-to 3.5,1.8,0 \
  --ros --speed 1 --duration-s 30 --out "$out/on" > "$out/on.log" 2>&1 &
sim=$!
timeout 40 "$peer" --stay --timeout-s 31 --csv "$out/on_peer.csv" > "$out/on_peer.json" || true
wait $sim || true  # the outcome is in its summary.json
for i in $(seq 1 "$goal_runs"); do
  echo "bench_ros: goal $i/$goal_runs" >&2
  timeout 40 "$bin" sim --config "$cfg" --world "$world" --map "$out/map.tpm" --ros --speed 1 \
    --duration-s 12 --out "$out/goal$i" > "$out/goal$i.log" 2>&1 &
  sim=$!
  timeout 20 "$peer" --goal 3.5,1.8,0 --timeout-s 10 > "$out/goal${i}_peer.json" || true
  wait $sim || true  # the outcome is in its summary.json
done
echo "bench_ros: slow subscriber" >&2
timeout 60 "$bin" sim --config "$cfg" --world "$world" --map "$out/map.tpm" --route-to 3.5,1.8,0 \
  --ros --speed 1 --duration-s 30 --out "$out/slow" > "$out/slow.log" 2>&1 &
sim=$!
timeout 40 "$peer" --stay --timeout-s 31 --slow-ms 300 > "$out/slow_peer.json" || true
wait $sim || true  # the outcome is in its summary.json
python3 - "$out" "$goal_runs" <<'PY'
import csv, json, sys
out, runs = sys.argv[1], int(sys.argv[2])

def pct(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * len(xs)))] if xs else float("nan")

def median(xs):
    return pct(xs, 0.5)

sent = {}
for r in csv.DictReader(open(out + "/on/ros_timing.csv")):
    sent[(r["topic"], int(r["stamp_ns"]))] = (int(r["queued_mono_ns"]), int(r["published_mono_ns"]))
to_sub = {}
for r in csv.DictReader(open(out + "/on_peer.csv")):
    k = (r["topic"], int(r["stamp_ns"]))
    if k in sent:
        to_sub.setdefault(r["topic"], []).append((int(r["received_mono_ns"]) - sent[k][0]) / 1e3)
to_pub = {}
for (topic, _), (q, p) in sent.items():
    to_pub.setdefault(topic, []).append((p - q) / 1e3)
print("| topic | messages | queue -> publish p50 / p99 (us) | channel -> subscriber p50 / p99 (us) |")
print("|---|---|---|---|")
for topic in ["/odom", "/scan", "/scan_front", "/toponav/map_pose", "/toponav/health"]:
    a, b = to_pub.get(topic, []), to_sub.get(topic, [])
    print(f"| {topic} | {len(b)} | {pct(a, .5):.0f} / {pct(a, .99):.0f} | {pct(b, .5):.0f} / {pct(b, .99):.0f} |")
print()
g = []
for i in range(1, runs + 1):
    p = json.load(open(f"{out}/goal{i}_peer.json"))
    if p["goal_to_route_ms"] >= 0:
        g.append(p["goal_to_route_ms"])
print(f"goal -> route: {len(g)} of {runs} runs, median {median(g):.0f} ms, max {max(g) if g else float('nan'):.0f} ms"
      " (the planner runs every 200 ms with --ros)")
print()
print("| run | bridge | frames | missed | lateness p50 / p99 / max (us) |")
print("|---|---|---|---|---|")
for name, bridge in [("off", "off"), ("on", "on, 1 subscriber"), ("slow", "on, slow subscriber")]:
    s = json.load(open(f"{out}/{name}/summary.json"))["pacing"]
    print(f"| {name} | {bridge} | {s['frames']} | {s['missed_frames']} | {s['lateness_us_p50']:.0f} / {s['lateness_us_p99']:.0f} / {s['lateness_us_max']:.0f} |")
slow = json.load(open(out + "/slow/summary.json"))["ros"]
sp = json.load(open(out + "/slow_peer.json"))
scans_sent = sum(1 for r in csv.DictReader(open(out + "/slow/ros_timing.csv")) if r["topic"] == "/scan")
print()
print(f"slow subscriber: received {sp['counts'].get('/scan', 0)} of {scans_sent} /scan messages "
      f"(roscpp's publisher queue of 20 drops the rest); the bridge dropped {slow['dropped_full']} "
      f"on a full queue, published {slow['published']} of {slow['sent']} sent")
PY
