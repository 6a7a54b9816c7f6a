#!/usr/bin/env bash
# Runs `toponav bench nav` over a folder of scenarios (default: config/scenarios/nav) and prints
# tables like thesis tables 2.1 and 2.3: time, normalized path length and arrival heading error
# for the reactive navigator and A* + DWA, per scenario and averaged. With --barn DIR it runs
# every BARN world in DIR instead and prints the challenge's success, collisions, time and score.
# With --config F every run uses that config (default: the built-in defaults, which localize on
# the robot's own scans, localization.keyframes, and plan A* + DWA's A* on a worker,
# nav.astar_on_worker; config/kobuki.yaml: the same with the camera on;
# config/thesis_baseline.yaml: on odometry, A* inline on a 24 m window, as the thesis ran it).
#   scripts/bench_nav.sh [SCENARIO_DIR] [--barn WORLD_DIR] [--config F] [--json OUT.json]
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=build/toponav
[[ -x $BIN ]] || bash scripts/build.sh >/dev/null
DIR=config/scenarios/nav
BARN=""
OUT=""
CONFIG=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --barn) BARN=$2; shift 2 ;;
    --json) OUT=$2; shift 2 ;;
    --config) CONFIG=(--config "$2"); shift 2 ;;
    *) DIR=$1; shift ;;
  esac
done
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# run_all OPTION EXTENSION FILE...: one `bench nav OPTION FILE` per file, with progress.
run_all() {
  local option=$1 ext=$2 i=0
  shift 2
  for f in "$@"; do
    i=$((i + 1))
    printf '\r[%d/%d] %s' "$i" "$#" "$(basename "$f")" >&2
    "$BIN" bench nav "${CONFIG[@]}" "$option" "$f" --json --out "$TMP/run" > "$TMP/$(basename "$f" "$ext").json"
  done
}
if [[ -n $BARN ]]; then
  run_all --world .world "$BARN"/world_*.world
else
  run_all --scenario .yaml "$DIR"/*.yaml
fi
echo >&2
python3 - "$TMP" "${OUT}" <<'PY'
import glob, json, os, sys
tmp, out = sys.argv[1], sys.argv[2]
docs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(tmp, "*.json")))]
if out:
    json.dump(docs, open(out, "w"), indent=1)
def run(d, name):
    r = next(r for r in d["runs"] if r["planner"] == name)
    if "error" in r:  # refused (for example unschedulable): show it as empty
        r = dict(r, time_s=float("nan"), normalized_path_length=float("nan"),
                 heading_error_rad_mean=float("nan"), goals_arrived=0,
                 goals_total=len(d["runs"][0].get("heading_error_rad", [])), collisions=0,
                 controller_us_p99=float("nan"),
                 barn={"success": False, "kobuki_time_s": 0.0, "score": 0.0})
    return r
barn = any("barn" in r for d in docs for r in d["runs"])
if barn:
    print("| planner | worlds | success | collisions | mean time (s) | mean score |")
    print("|---|---|---|---|---|---|")
    for name in ("reactive", "astar-dwa"):
        rs = [run(d, name) for d in docs]
        ok = [r for r in rs if r["barn"]["success"]]
        t = sum(r["barn"]["kobuki_time_s"] for r in ok) / max(1, len(ok))
        print("| %s | %d | %.3f | %.3f | %.1f | %.4f |" % (
            name, len(rs), len(ok) / len(rs), sum(r["collisions"] > 0 for r in rs) / len(rs), t,
            sum(r["barn"]["score"] for r in rs) / len(rs)))
    sys.exit(0)
print("| scenario | time (s) reactive | A*+DWA | norm. path reactive | A*+DWA | heading err (rad) reactive | A*+DWA | goals reactive | A*+DWA | collisions |")
print("|---|---|---|---|---|---|---|---|---|---|")
tot = {"n": 0}
for d in docs:
    name = os.path.basename(d["scenario"]).replace(".yaml", "")
    a, b = run(d, "reactive"), run(d, "astar-dwa")
    print("| %s | %.1f | %.1f | %.2f | %.2f | %.3f | %.3f | %d/%d | %d/%d | %d / %d |" % (
        name, a["time_s"], b["time_s"], a["normalized_path_length"], b["normalized_path_length"],
        a["heading_error_rad_mean"], b["heading_error_rad_mean"], a["goals_arrived"],
        a["goals_total"], b["goals_arrived"], b["goals_total"], a["collisions"], b["collisions"]))
    for k, r in (("a", a), ("b", b)):
        for m in ("time_s", "normalized_path_length", "heading_error_rad_mean"):
            tot[k + m] = tot.get(k + m, 0.0) + r[m]
    tot["n"] += 1
n = max(1, tot["n"])
print("| **mean** | %.1f | %.1f | %.2f | %.2f | %.3f | %.3f | | | |" % (
    tot.get("atime_s", 0) / n, tot.get("btime_s", 0) / n, tot.get("anormalized_path_length", 0) / n,
    tot.get("bnormalized_path_length", 0) / n, tot.get("aheading_error_rad_mean", 0) / n,
    tot.get("bheading_error_rad_mean", 0) / n))
p99 = [run(d, "reactive")["controller_us_p99"] for d in docs]
print("\nreactive controller p99 per scenario (us): " + ", ".join("%.0f" % v for v in p99))
PY
