#!/usr/bin/env python3
"""Prints scripts/bench_nav.sh's tables from `toponav bench nav --json` documents.

  bench_nav_tables.py DIR [OUT.json]

DIR holds one document per scenario or BARN world; OUT.json gets them all. Scenarios: per
scenario and per planner (both from the same run), the goals arrived of those the robot's disk
can reach on the true map, collisions, time, path length over the shortest path, arrival
heading error and the controller's CPU p50 / p99, then each planner's totals. BARN worlds:
success, collisions, time of the successes, both challenge scores (2022-2025: T_opt /
clip(t, 4 T_opt, 8 T_opt), at most 0.25; 2026: clip at 2 T_opt, at most 0.5) and the
controller's p50 / p99 (medians over the worlds).
"""
import glob
import json
import math
import os
import statistics
import sys

PLANNERS = ("reactive", "astar-dwa")


def run(doc, name):
    r = next(r for r in doc["runs"] if r["planner"] == name)
    if "error" in r:  # refused (for example unschedulable): shown as nothing done
        nan = float("nan")
        r = dict(r, time_s=nan, normalized_path_length=nan, heading_error_rad_mean=nan,
                 goals_arrived=0, goals_arrived_reachable=0, collisions=0,
                 controller_us_p50=nan, controller_us_p99=nan,
                 barn={"success": False, "kobuki_time_s": 0.0, "score": 0.0,
                       "score_2022": 0.0})
    return r


def goals(doc):
    g = doc["goals"]
    return g if isinstance(g, int) else len(g)


def median(values):
    values = [v for v in values if not math.isnan(v)]
    return statistics.median(values) if values else float("nan")


def barn_table(docs):
    print("| planner | worlds | success | collisions | mean time of successes (s) | "
          "score 2022-2025 (max 0.25) | score 2026 (max 0.5) | controller p50 / p99 (µs) |")
    print("|---|---|---|---|---|---|---|---|")
    for name in PLANNERS:
        rs = [run(d, name) for d in docs]
        ok = [r for r in rs if r["barn"]["success"]]
        t = sum(r["barn"]["kobuki_time_s"] for r in ok) / max(1, len(ok))
        print("| %s | %d | %.3f | %.3f | %.1f | %.4f | %.4f | %.0f / %.0f |" % (
            name, len(rs), len(ok) / len(rs), sum(r["collisions"] > 0 for r in rs) / len(rs), t,
            sum(r["barn"]["score_2022"] for r in rs) / len(rs),
            sum(r["barn"]["score"] for r in rs) / len(rs),
            median([r["controller_us_p50"] for r in rs]),
            median([r["controller_us_p99"] for r in rs])))


def scenario_table(docs):
    print("| scenario | planner | goals arrived (reachable / all) | collisions | time (s) | "
          "path ratio | heading err (rad) | controller p50 / p99 (µs) |")
    print("|---|---|---|---|---|---|---|---|")
    totals = {name: [] for name in PLANNERS}
    for d in docs:
        scenario = os.path.basename(d["scenario"]).replace(".yaml", "")
        for name in PLANNERS:
            r = run(d, name)
            totals[name].append((d, r))
            print("| %s | %s | %d (%d / %d) | %d | %.1f | %.2f | %.3f | %.0f / %.0f |" % (
                scenario, name, r["goals_arrived"], d.get("goals_reachable", goals(d)),
                goals(d), r["collisions"], r["time_s"], r["normalized_path_length"],
                r["heading_error_rad_mean"], r["controller_us_p50"], r["controller_us_p99"]))
    for name in PLANNERS:
        pairs = totals[name]
        n = max(1, len(pairs))
        print("| **total** | **%s** | **%d (%d / %d)** | %d | %.1f mean | %.2f mean | %.3f mean | "
              "%.0f / %.0f median |" % (
                  name, sum(r["goals_arrived_reachable"] for _, r in pairs),
                  sum(d.get("goals_reachable", goals(d)) for d, _ in pairs),
                  sum(goals(d) for d, _ in pairs), sum(r["collisions"] for _, r in pairs),
                  sum(r["time_s"] for _, r in pairs) / n,
                  sum(r["normalized_path_length"] for _, r in pairs) / n,
                  sum(r["heading_error_rad_mean"] for _, r in pairs) / n,
                  median([r["controller_us_p50"] for _, r in pairs]),
                  median([r["controller_us_p99"] for _, r in pairs])))


def main():
    docs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(sys.argv[1], "*.json")))]
    if len(sys.argv) > 2 and sys.argv[2]:
        json.dump(docs, open(sys.argv[2], "w"), indent=1)
    if any("barn" in r for d in docs for r in d["runs"]):
        barn_table(docs)
    else:
        scenario_table(docs)


if __name__ == "__main__":
    main()
