// `toponav decode kobuki|scip FILE`: one JSON object per line for every frame or reply in a raw
// byte capture, with its byte offset; bad frames are reported as {"offset":N,"error":...}. Exit
// code 0 (even when frames were bad), 2 when the file cannot be read.
#include "exec/app/cli/command.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <vector>

#include "exec/input_file.h"
#include "hal/kobuki/kobuki_protocol.h"
#include "hal/urg/scip_protocol.h"

namespace toponav::app::cli {
namespace {

bool ReadBytes(const std::string& path, std::vector<uint8_t>* bytes) {
  if (!exec::CheckInputFile(path, "capture").ok()) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

// The capture's bytes; false (the reason on stderr) when it cannot be read or is empty.
bool LoadCapture(const std::string& path, std::vector<uint8_t>* bytes) {
  if (!ReadBytes(path, bytes)) {
    std::cerr << path << ": cannot read capture\n";
    return false;
  }
  if (bytes->empty()) {
    std::cerr << path << ": empty capture: no bytes to decode\n";
    return false;
  }
  return true;
}

nlohmann::json FeedbackJson(const hal::kobuki::Feedback& f) {
  nlohmann::json j;
  const hal::BaseFeedback& b = f.base;
  if (f.has_basic) {
    j["basic"] = {{"timestamp_ms", b.device_time_ms},
                  {"bumper", b.bumper},
                  {"wheel_drop", b.wheel_drop},
                  {"cliff", b.cliff},
                  {"left_encoder", b.left_encoder},
                  {"right_encoder", b.right_encoder},
                  {"left_pwm", b.left_pwm},
                  {"right_pwm", b.right_pwm},
                  {"buttons", b.buttons},
                  {"charger", b.charger},
                  {"battery_v", b.battery_v},
                  {"overcurrent", b.overcurrent}};
  }
  if (f.has_inertial) {
    j["inertial"] = {{"angle_deg", static_cast<int16_t>(f.raw_angle_cdeg) * 0.01},
                     {"angle_rate_dps", f.raw_rate_cdps * 0.01}};
  }
  if (f.has_cliff) j["cliff_adc"] = {b.cliff_adc[0], b.cliff_adc[1], b.cliff_adc[2]};
  if (f.has_current) j["current_a"] = {b.current_a[0], b.current_a[1]};
  if (f.has_gyro) {
    nlohmann::json g = nlohmann::json::array();
    for (int s = 0; s < f.gyro_samples; ++s) {
      const auto& v = f.gyro_dps[static_cast<size_t>(s)];
      // The sensor's resolution is 0.00875 deg/s: six decimals print it exactly.
      auto round6 = [](double x) { return std::round(x * 1e6) / 1e6; };
      g.push_back({round6(v[0]), round6(v[1]), round6(v[2])});
    }
    j["gyro_dps"] = g;
  }
  return j;
}

int DecodeKobukiFile(const std::string& path, std::ostream& out) {
  std::vector<uint8_t> bytes;
  if (!LoadCapture(path, &bytes)) return 2;
  hal::kobuki::FrameParser parser;
  size_t fed = 0;
  std::vector<hal::kobuki::Command> commands;
  while (true) {
    uint64_t offset = 0;
    const auto e = parser.Next(&offset);
    if (e == hal::kobuki::FrameParser::Event::kNone) {
      if (fed == bytes.size()) break;
      const size_t n = std::min<size_t>(512, bytes.size() - fed);
      parser.Push({bytes.data() + fed, n});
      fed += n;
      continue;
    }
    nlohmann::json j = {{"offset", offset}};
    if (e == hal::kobuki::FrameParser::Event::kChecksumError) {
      j["error"] = "checksum";
    } else if (e == hal::kobuki::FrameParser::Event::kLengthError) {
      j["error"] = "length";
    } else {
      const auto payload = parser.payload();
      // Feedback always carries the basic sensor data (id 1, 15 bytes); commands never do.
      bool command = true;
      for (size_t i = 0; i + 1 < payload.size(); i += 2U + payload[i + 1]) {
        if (payload[i] == 1 && payload[i + 1] == 15) command = false;
      }
      if (command) {
        commands.clear();
        if (!hal::kobuki::DecodeCommands(payload, &commands)) {
          j["error"] = "length";
        } else {
          for (const auto& c : commands) {
            if (c.kind == hal::kobuki::Command::Kind::kBaseControl) {
              j["base_control"] = {{"speed_mm_s", c.speed_mm_s}, {"radius_mm", c.radius_mm}};
            } else {
              j["command_id"] = c.id;
            }
          }
        }
      } else {
        hal::kobuki::Feedback f;
        if (!hal::kobuki::DecodeFeedback(payload, &f)) {
          j["error"] = "length";
        } else {
          j.update(FeedbackJson(f));
        }
      }
    }
    out << j.dump() << "\n";
  }
  return 0;
}

int DecodeScipFile(const std::string& path, std::ostream& out) {
  std::vector<uint8_t> bytes;
  if (!LoadCapture(path, &bytes)) return 2;
  hal::urg::ReplyParser parser;
  parser.Push(bytes);
  const uint8_t lf = '\n';
  parser.Push({&lf, 1});  // a capture may stop before the reply's closing empty line
  hal::urg::ScipReply r;
  hal::urg::ScipScan scan;
  while (parser.Next(&r)) {
    nlohmann::json j = {{"offset", r.offset}};
    switch (r.error) {
      case hal::urg::ScipReply::Error::kSum:
        j["error"] = "sum";
        break;
      case hal::urg::ScipReply::Error::kEcho:
        j["error"] = "echo";
        break;
      case hal::urg::ScipReply::Error::kFormat:
        j["error"] = "length";
        break;
      case hal::urg::ScipReply::Error::kNone:
        j["command"] = r.echo;
        j["status"] = r.status;
        if (DecodeScan(r, &scan)) {
          j["timestamp_ms"] = scan.timestamp_ms;
          j["ranges_mm"] = scan.values;
        } else if (r.line_count > 0) {
          std::vector<std::string> lines(r.lines.begin(),
                                         r.lines.begin() + static_cast<ptrdiff_t>(r.line_count));
          j["lines"] = lines;
        }
        break;
    }
    out << j.dump() << "\n";
  }
  return 0;
}

}  // namespace

void AddDecodeCommand(CLI::App& app, Commands* commands) {
  struct Options {
    std::string kind, path;
  };
  auto o = std::make_shared<Options>();
  CLI::App* decode =
      app.add_subcommand("decode", "print a raw Kobuki or SCIP 2.0 capture as JSON lines");
  decode->add_option("protocol", o->kind, "kobuki or scip")
      ->required()
      ->check(CLI::IsMember({"kobuki", "scip"}));
  decode->add_option("file", o->path, "raw byte capture")->required();
  commands->Add(decode, [o] {
    return o->kind == "kobuki" ? DecodeKobukiFile(o->path, std::cout)
                               : DecodeScipFile(o->path, std::cout);
  });
}

}  // namespace toponav::app::cli
