#include "exec/app/bench/bench_hal.h"

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <vector>

#include "exec/app/report/sample_stats.h"
#include "exec/app/session/session.h"
#include "exec/clock.h"
#include "hal/kobuki/kobuki_protocol.h"
#include "hal/sim/sim_urg.h"
#include "hal/urg/scip_protocol.h"

namespace toponav::app::bench {
namespace {

double Median(const std::vector<double>& v) { return Quantile(v, 0.5); }

// 4000 feedback frames as the simulated base emits them (basic, inertial, cliff, current).
std::vector<uint8_t> KobukiStream() {
  std::vector<uint8_t> bytes;
  std::array<uint8_t, hal::kobuki::kMaxFrameBytes> frame{};
  for (int i = 0; i < 4000; ++i) {
    std::array<uint8_t, 38> p{};
    p[0] = 1;
    p[1] = 15;
    p[2] = static_cast<uint8_t>(i);
    p[7] = static_cast<uint8_t>(i * 3);
    p[17] = 4;
    p[18] = 7;
    p[26] = 5;
    p[27] = 6;
    p[34] = 6;
    p[35] = 2;
    const size_t n = hal::kobuki::EncodeFrame(p, frame);
    bytes.insert(bytes.end(), frame.begin(), frame.begin() + static_cast<ptrdiff_t>(n));
  }
  return bytes;
}

class Ramp final : public hal::sim::RangeSource {
 public:
  double Range(double t, double a, double /*max*/) override {
    return 1.0 + 0.5 * std::sin(3 * a + t);
  }
};

// 400 MD scans (682 steps, 3-character data) as the simulated URG-04LX emits them.
std::vector<uint8_t> ScipStream() {
  Ramp ramp;
  hal::sim::SimUrgParams params;
  params.scan_every_frames = 1;
  hal::sim::SimUrg urg(params, 1, &ramp);
  const std::string md = hal::urg::MdCommand(44, 725, 0, 0, 0);
  std::vector<uint8_t> out;
  std::array<uint8_t, 1 << 16> buf{};
  urg.driver_port()->Write({reinterpret_cast<const uint8_t*>("SCIP2.0\n"), 8});
  urg.driver_port()->Write({reinterpret_cast<const uint8_t*>(md.data()), md.size()});
  for (int f = 0; f < 402; ++f) {
    urg.Advance(f, exec::Milliseconds(100 + 20 * f));
    for (size_t n; (n = urg.driver_port()->Read(buf)) > 0;)
      out.insert(out.end(), buf.begin(), buf.begin() + static_cast<ptrdiff_t>(n));
  }
  return out;
}

}  // namespace

nlohmann::json BenchHal(const BenchHalArgs& args) {
  nlohmann::json out;
  out["bench"] = "hal";
  const std::vector<uint8_t> kobuki = KobukiStream();
  const std::vector<uint8_t> scip = ScipStream();
  std::vector<double> kobuki_mbps, scip_mbps;
  size_t frames = 0, scans = 0;
  for (int rep = 0; rep < args.repeats; ++rep) {
    hal::kobuki::FrameParser parser;
    hal::kobuki::Feedback fb;
    frames = 0;
    const exec::Duration t0 = exec::ThreadCpuNow();
    for (size_t i = 0; i < kobuki.size(); i += 512) {
      parser.Push({kobuki.data() + i, std::min<size_t>(512, kobuki.size() - i)});
      while (parser.Next() == hal::kobuki::FrameParser::Event::kFrame) {
        frames += hal::kobuki::DecodeFeedback(parser.payload(), &fb) ? 1 : 0;
      }
    }
    kobuki_mbps.push_back(static_cast<double>(kobuki.size()) / 1e6 /
                          exec::ToSeconds(exec::ThreadCpuNow() - t0));

    hal::urg::ReplyParser rp;
    hal::urg::ScipReply reply;
    hal::urg::ScipScan scan;
    scans = 0;
    const exec::Duration t1 = exec::ThreadCpuNow();
    for (size_t i = 0; i < scip.size(); i += 4096) {
      rp.Push({scip.data() + i, std::min<size_t>(4096, scip.size() - i)});
      while (rp.Next(&reply)) scans += hal::urg::DecodeScan(reply, &scan) ? 1 : 0;
    }
    scip_mbps.push_back(static_cast<double>(scip.size()) / 1e6 /
                        exec::ToSeconds(exec::ThreadCpuNow() - t1));
  }
  // Line rates the decoders must keep up with: Kobuki 115200 8N1 (11.52 kB/s), URG-04LX MD at
  // 10 Hz (2137 B per scan, 21.4 kB/s; protocols.md).
  out["kobuki"] = {{"input", "4000 simulated feedback frames (basic+inertial+cliff+current)"},
                   {"bytes", kobuki.size()},
                   {"frames_decoded", frames},
                   {"throughput_mb_s_median", Median(kobuki_mbps)},
                   {"line_rate_kb_s", 11.52},
                   {"x_line_rate", Median(kobuki_mbps) * 1000.0 / 11.52}};
  out["scip"] = {{"input", "400 simulated URG-04LX MD scans, steps 44..725"},
                 {"bytes", scip.size()},
                 {"scans_decoded", scans},
                 {"throughput_mb_s_median", Median(scip_mbps)},
                 {"line_rate_kb_s", 21.37},
                 {"x_line_rate", Median(scip_mbps) * 1000.0 / 21.37}};

  std::vector<double> speeds;
  const std::string dir =
      std::filesystem::temp_directory_path() / ("toponav_bench_hal_" + std::to_string(getpid()));
  for (int rep = 0; rep < 3; ++rep) {
    SimArgs sim;
    sim.scenario_path = args.scenario;
    sim.out_dir = dir;
    sim.duration_s = args.sim_s;
    sim.quiet = true;
    sim.config.devices.camera_enabled = true;  // the whole stack: base, two lasers, camera
    const SessionResult r = RunSim(sim);
    speeds.push_back(static_cast<double>(r.frames) * 0.02 / std::max(r.wall_s, 1e-9));
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  out["simulation"] = {
      {"input", args.scenario.empty() ? "empty 12 m room, scripted square" : args.scenario},
      {"devices", "Kobuki 50 Hz, two URG-04LX at 10 Hz over SCIP 2.0, camera 640x142 at 2 Hz"},
      {"sim_s", args.sim_s},
      {"speed_x_realtime_median", Median(speeds)},
      {"goal_x_realtime", 200}};
  return out;
}

}  // namespace toponav::app::bench
