#include "exec/app/bench/bench_scan_match.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "algorithms/localization/ceres_refine.h"
#include "algorithms/localization/scan_matcher.h"
#include "exec/app/bench/pcl_icp.h"
#include "exec/app/datasets/laser_logs.h"
#include "exec/app/report/sample_stats.h"

namespace toponav::app::bench {

using datasets::LogScan;

namespace {

using algorithms::Between;
using algorithms::Compose;
using algorithms::Pose2d;
using algorithms::WrapAngle;

const char* kMethods[] = {"disk", "disk-irls", "disk-ceres", "pcl-icp"};
constexpr int kMethodCount = 4;

// One method on one pair: the current scan's pose in the reference frame.
Pose2d RunMethod(int method, algorithms::ScanMatcher* m, const LogScan& ref, const LogScan& cur,
                 const Pose2d& guess) {
  if (method == 3) return PclIcp(ref.xs, ref.ys, cur.xs, cur.ys, guess).pose;
  m->SetReference(ref.xs, ref.ys);
  m->SetCurrent(cur.xs, cur.ys);
  const algorithms::MatchResult disks = m->MatchDisks(guess);
  const Pose2d start = disks.ok ? disks.pose : guess;
  if (method == 0) return start;
  if (method == 1)
    return m->Match(guess).pose;  // the stack's: disks, then refinement (and the
                                  // corridor-axis re-start, scan_matcher.h)
  return algorithms::RefineWithCeres(*m, start).pose;
}

struct Stats {
  std::vector<double> trans, rot, ms;
  int success = 0;
};

// The relation metric: mean |translation| (m) and |rotation| (deg) of (x1^-1 x2) (-) relation.
struct Relation {
  double t1, t2;
  Pose2d rel;
};

exec::Status LoadRelations(const std::string& path, std::vector<Relation>* out) {
  std::ifstream in(path);
  if (!in) return exec::Status::Error(path + ": cannot read relations");
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Relation r;
    double z, roll, pitch;
    if (!(ls >> r.t1 >> r.t2 >> r.rel.x_m >> r.rel.y_m >> z >> roll >> pitch >> r.rel.yaw_rad)) {
      return exec::Status::Error(path + ":" + std::to_string(n) + ": needs t1 t2 x y z r p yaw");
    }
    out->push_back(r);
  }
  return exec::Status::Ok();
}

// Absolute stamps of the scans: the JSON's keys (absolute clf stamps), matched to each scan's
// relative stamp + the offset given in the data README.
exec::Status LoadStamps(const std::string& path, const std::vector<LogScan>& scans,
                        std::vector<double>* abs) {
  std::ifstream in(path);
  if (!in) return exec::Status::Error(path + ": cannot read stamps");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("map") || !j["map"].is_object()) {
    return exec::Status::Error(path + ": not a JSON object with a 'map' of stamps");
  }
  std::vector<double> keys;
  for (const auto& [k, v] : j["map"].items()) {
    (void)v;
    char* end = nullptr;
    const double t = std::strtod(k.c_str(), &end);
    if (end != k.c_str()) keys.push_back(t);
  }
  std::sort(keys.begin(), keys.end());
  constexpr double kOffsetS = 976052857.337;
  abs->assign(scans.size(), -1.0);
  for (size_t i = 0; i < scans.size(); ++i) {
    const double t = scans[i].stamp_s + kOffsetS;
    auto it = std::lower_bound(keys.begin(), keys.end(), t);
    double best = 1e9, best_t = -1.0;
    for (auto jt : {it, it == keys.begin() ? it : it - 1}) {
      if (jt != keys.end() && std::abs(*jt - t) < best) best = std::abs(*jt - t), best_t = *jt;
    }
    if (best < 0.05) (*abs)[i] = best_t;
  }
  return exec::Status::Ok();
}

nlohmann::json ScoreRelations(const std::vector<Pose2d>& traj, const std::vector<double>& abs,
                              const std::vector<Relation>& relations) {
  std::map<long long, size_t> index;  // stamp in us -> scan
  for (size_t i = 0; i < abs.size(); ++i) {
    if (abs[i] > 0) index[std::llround(abs[i] * 1e6)] = i;
  }
  const auto find = [&](double t) -> long {
    // "Exactly": the relation files and the JSON print the same stamps to the microsecond.
    auto it = index.lower_bound(std::llround(t * 1e6) - 2);
    if (it == index.end() || std::abs(it->first - std::llround(t * 1e6)) > 2) return -1;
    return static_cast<long>(it->second);
  };
  std::vector<double> et, er;
  for (const Relation& r : relations) {
    const long a = find(r.t1), b = find(r.t2);
    if (a < 0 || b < 0) continue;
    const Pose2d e =
        Between(r.rel, Between(traj[static_cast<size_t>(a)], traj[static_cast<size_t>(b)]));
    et.push_back(std::hypot(e.x_m, e.y_m));
    er.push_back(std::abs(WrapAngle(e.yaw_rad)) * 180.0 / M_PI);
  }
  return {{"relations", et.size()},
          {"relation_trans_m_mean", Mean(et)},
          {"relation_rot_deg_mean", Mean(er)}};
}

// The relations and the scans' absolute stamps, when --relations is given.
exec::Status LoadRelationInputs(const BenchScanMatchArgs& args, const std::vector<LogScan>& scans,
                                std::vector<Relation>* relations, std::vector<double>* abs) {
  if (args.relations.empty()) return exec::Status::Ok();
  if (exec::Status r = LoadRelations(args.relations, relations); !r.ok()) return r;
  if (args.stamps.empty()) {
    return exec::Status::Error("--relations needs --stamps (absolute stamps of the scans)");
  }
  return LoadStamps(args.stamps, scans, abs);
}

// Every method on the same perturbed pairs (scan i against scan i + gap); progress on stderr.
void MatchPairs(const BenchScanMatchArgs& args, const std::vector<LogScan>& scans,
                Stats (&stats)[kMethodCount]) {
  algorithms::ScanMatcher matcher;
  std::mt19937_64 rng(args.seed);
  std::uniform_real_distribution<double> dir(0.0, 2.0 * M_PI);
  std::bernoulli_distribution sign(0.5);
  size_t pairs = scans.size() - static_cast<size_t>(args.gap);
  if (args.max_pairs > 0) pairs = std::min(pairs, static_cast<size_t>(args.max_pairs));
  const bool tty = isatty(STDERR_FILENO) != 0;
  for (size_t i = 0; i < pairs; ++i) {
    const LogScan& ref = scans[i];
    const LogScan& cur = scans[i + static_cast<size_t>(args.gap)];
    const Pose2d truth = Between(ref.pose, cur.pose);
    const double a = dir(rng);
    const Pose2d guess = {truth.x_m + args.perturb_m * std::cos(a),
                          truth.y_m + args.perturb_m * std::sin(a),
                          WrapAngle(truth.yaw_rad + (sign(rng) ? 1 : -1) * args.perturb_rad)};
    for (int m = 0; m < kMethodCount; ++m) {
      const auto t0 = std::chrono::steady_clock::now();
      const Pose2d est = RunMethod(m, &matcher, ref, cur, guess);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const double et = std::hypot(est.x_m - truth.x_m, est.y_m - truth.y_m);
      const double er = std::abs(WrapAngle(est.yaw_rad - truth.yaw_rad));
      stats[m].trans.push_back(et);
      stats[m].rot.push_back(er);
      stats[m].ms.push_back(ms);
      if (et <= 0.1 && er <= 0.05) ++stats[m].success;
    }
    if (tty && (i % 20 == 0 || i + 1 == pairs)) {
      std::fprintf(stderr, "\rscan-match %zu/%zu pairs", i + 1, pairs);
    }
  }
  if (tty) std::fprintf(stderr, "\n");
}

// Chains method m's sequential matches from the first corrected pose; each guess is the previous
// step's motion (constant velocity), as a scan-matching odometry would. Consecutive scans of
// these logs are up to a metre apart: the disks start wide.
std::vector<Pose2d> ChainedTrajectory(int m, const std::vector<LogScan>& scans) {
  algorithms::ScanMatchParams wide;
  wide.match_start_m = 1.2;
  wide.heading_window_rad = 0.6;  // the constant-velocity guess's heading is within this
  algorithms::ScanMatcher chain_matcher(wide);
  std::vector<Pose2d> traj(scans.size());
  traj[0] = scans[0].pose;
  Pose2d motion{};
  for (size_t k = 0; k + 1 < scans.size(); ++k) {
    const Pose2d step = RunMethod(m, &chain_matcher, scans[k], scans[k + 1], motion);
    motion = step;
    traj[k + 1] = Compose(traj[k], step);
  }
  return traj;
}

nlohmann::json MethodJson(int m, const Stats& st) {
  return {{"name", kMethods[m]},
          {"pairs", st.trans.size()},
          {"success_rate", st.trans.empty() ? 0.0
                                            : static_cast<double>(st.success) /
                                                  static_cast<double>(st.trans.size())},
          {"trans_error_m_mean", Mean(st.trans)},
          {"trans_error_m_median", Quantile(st.trans, 0.5)},
          {"rot_error_rad_mean", Mean(st.rot)},
          {"rot_error_rad_median", Quantile(st.rot, 0.5)},
          {"time_ms_p50", Quantile(st.ms, 0.5)},
          {"time_ms_p99", Quantile(st.ms, 0.99)}};
}

}  // namespace

int BenchScanMatch(const BenchScanMatchArgs& args, nlohmann::json* out) {
  std::vector<LogScan> scans;
  const std::string log = args.carmen.empty() ? args.breezyslam : args.carmen;
  exec::Status s = args.carmen.empty() ? datasets::LoadBreezySlamLog(args.breezyslam, &scans)
                                       : datasets::LoadCarmenLog(args.carmen, &scans);
  if (!s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  if (args.gap < 1 || static_cast<size_t>(args.gap) >= scans.size()) {
    spdlog::error("--gap {} must be in [1, {})", args.gap, scans.size());
    return 2;
  }
  std::vector<Relation> relations;
  std::vector<double> abs;
  if (exec::Status r = LoadRelationInputs(args, scans, &relations, &abs); !r.ok()) {
    spdlog::error("{}", r.message());
    return 2;
  }
  Stats stats[kMethodCount];
  MatchPairs(args, scans, stats);
  nlohmann::json methods = nlohmann::json::array();
  for (int m = 0; m < kMethodCount; ++m) {
    nlohmann::json j = MethodJson(m, stats[m]);
    if (!relations.empty()) j.update(ScoreRelations(ChainedTrajectory(m, scans), abs, relations));
    methods.push_back(j);
  }
  *out = {{"log", log},
          {"gap", args.gap},
          {"perturb_m", args.perturb_m},
          {"perturb_rad", args.perturb_rad},
          {"seed", args.seed},
          {"success_rule", "within 0.1 m and 0.05 rad of the reference relative pose"},
          {"reference", args.carmen.empty() ? "wheel odometry (no ground truth in this log)"
                                            : "the log's corrected poses"},
          {"peer", "pcl-icp"},
          {"methods", methods}};
  if (!relations.empty()) {
    std::vector<Pose2d> corrected;
    for (const LogScan& sc : scans) corrected.push_back(sc.pose);
    (*out)["corrected_poses"] = ScoreRelations(corrected, abs, relations);
  }
  return 0;
}

}  // namespace toponav::app::bench
