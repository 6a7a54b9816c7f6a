#!/bin/sh
# explore_mission.sh TOPONAV WORLD METHOD OUT: `sim --mission explore` from nothing on WORLD with
# METHOD, recorded; the run must finish on its own with coverage >= 0.95 and no collision, write
# its map (vantage: explored_map.json with every node scan-matched or not, map.png), and replay
# bit for bit.
set -eu
bin=$1 world=$2 method=$3 out=$4
rm -rf "$out"
printf 'explore:\n  method: %s\n' "$method" > "$out.yaml"
"$bin" sim --world "$world" --mission explore --config "$out.yaml" --record --out "$out" > "$out.log"
grep -q "^exploration ($method): " "$out.log"
python3 - "$out" "$method" <<'PY'
import json, sys
out, method = sys.argv[1], sys.argv[2]
s = json.load(open(out + "/summary.json"))
e = s["exploration"]
assert e["method"] == method, e["method"]
assert e["finished"], "did not finish: " + e["end"]
assert e["coverage"] >= 0.95, e["coverage"]
assert s["collisions"] == 0, s["collisions"]
assert e["nodes"] >= 2, e["nodes"]
# The explore row's CPU p99 against its budget is RealtimeTest's (tests/tasks/realtime_test.cc):
# this run shares the machine with the rest of the suite.
assert e["explore_us_p99"] > 0, e["explore_us_p99"]
if method == "vantage":
    m = json.load(open(out + "/explored_map.json"))
    assert len(m["nodes"]) == e["nodes"], (len(m["nodes"]), e["nodes"])
    assert len(m["edges"]) == e["nodes"] - 1
    assert e["node_error_m_mean"] < 0.10, e["node_error_m_mean"]
PY
test -s "$out/map.png"
"$bin" replay "$out/run.bag" --verify | grep -q "every channel hash matches"
