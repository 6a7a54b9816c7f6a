#include "exec/app/config/config_fields.h"

#include <algorithm>
#include <utility>

namespace toponav::app {
namespace {

using algorithms::ParamRow;
using algorithms::ParamRows;

// The config's own quantities: what no task or algorithm owns.
ParamRows<ExecutiveConfig> ExecutiveRows() {
  static const ParamRow<ExecutiveConfig> kRows[] = {
      {"executive.frame_ms", &ExecutiveConfig::frame_ms, 1, 1000, "ms",
       "the minor frame: every task's period is a multiple of it"},
      {"executive.budget_margin", &ExecutiveConfig::budget_margin, 0.0, 0.9, "",
       "the share of each frame kept free of declared budgets"},
      {"executive.seed", &ExecutiveConfig::seed, 0.0, 1.8446744073709552e19, "",
       "the run's seed (the simulator's noise; the same seed, the same run)"},
      {"executive.realtime.sched_fifo", &ExecutiveConfig::sched_fifo, 0, 0, "",
       "on the robot: SCHED_FIFO for the executive's thread (needs the rtprio limit)"},
      {"executive.realtime.priority", &ExecutiveConfig::priority, 1, 99, "", "its priority"},
      {"executive.realtime.mlockall", &ExecutiveConfig::mlockall, 0, 0, "",
       "on the robot: lock the process's memory"},
  };
  return kRows;
}

ParamRows<RecordConfig> RecordRows() {
  static const ParamRow<RecordConfig> kRows[] = {
      {"record.chunk_kb", &RecordConfig::chunk_kb, 1, 65536, "kB", "the bag's chunk size"},
      {"record.log_kb_per_s", &RecordConfig::log_kb_per_s, 0.0, 1e6, "kB/s",
       "the log's rate assumed when checking the disk's room (docs/outputs.md)"},
      {"record.open_ended_s", &RecordConfig::open_ended_s, 0.0, 1e7, "s",
       "the duration assumed for a run until Ctrl-C"},
      {"record.keep_free_mb", &RecordConfig::keep_free_mb, 0, 1 << 20, "MB",
       "recording stops when the disk has this little room left (for the map and summary)"},
  };
  return kRows;
}

ParamRows<RobotConfig> RobotRows() {
  static const ParamRow<RobotConfig> kRows[] = {
      {"robot.wheel_radius_m", &RobotConfig::wheel_radius_m, 0.005, 0.5, "m", "wheel radius"},
      {"robot.ticks_per_rev", &RobotConfig::ticks_per_rev, 1.0, 1e6, "",
       "encoder ticks per wheel revolution"},
      {"robot.radius_m", &RobotConfig::radius_m, 0.05, 1.0, "m",
       "the robot's footprint radius (every planner's and the exploration's)"},
      {"robot.laser_front.x_m", &RobotConfig::laser_front_x_m, -1.0, 1.0, "m",
       "front laser's mount in base_link"},
      {"robot.laser_front.y_m", &RobotConfig::laser_front_y_m, -1.0, 1.0, "m",
       "its lateral offset"},
      {"robot.laser_front.yaw_rad", &RobotConfig::laser_front_yaw_rad, -3.15, 3.15, "rad",
       "its heading"},
      {"robot.laser_rear.x_m", &RobotConfig::laser_rear_x_m, -1.0, 1.0, "m",
       "rear laser's mount in base_link"},
      {"robot.laser_rear.y_m", &RobotConfig::laser_rear_y_m, -1.0, 1.0, "m", "its lateral offset"},
      {"robot.laser_rear.yaw_rad", &RobotConfig::laser_rear_yaw_rad, -3.15, 3.15, "rad",
       "its heading (backwards)"},
  };
  return kRows;
}

ParamRows<NavConfig> NavRows() {
  static const ParamRow<NavConfig> kRows[] = {
      {"nav.guide", &NavConfig::guide, 0, 0, "",
       "a route over what the lasers have mapped, for both controllers (beyond the thesis)"},
  };
  return kRows;
}

ParamRows<LocalizationConfig> LocalizationRows() {
  using L = LocalizationConfig;
  static const ParamRow<L> kRows[] = {
      {"localization.enabled", &L::enabled, 0, 0, "",
       "localize against the reference nodes of a map (--map) or the robot's keyframes"},
      {"localization.laser_every", &L::laser_every, 1, 100, "",
       "every n-th merged scan is matched"},
      {"localization.camera_every_frames", &L::camera_every_frames, 1, 1000, "",
       "every n-th camera frame is matched"},
      {"localization.match_degenerate_info", &L::match_degenerate_info, 0.0, 1e4, "",
       "laser_loc keeps the EKF's prior along a direction the scan constrains less (0: off)"},
      {"localization.match_spacing_m", &L::match_spacing_m, 0.0, 1.0, "m",
       "laser_loc refines with scan points at least this far apart (0: every point)"},
      {"localization.give_up_s", &L::give_up_s, 0.0, 1e5, "s",
       "a map run with no fix this long after the EKF started ends not_localized (0: never)"},
      {"localization.keyframes", &L::keyframes, 0, 0, "",
       "with no map, driving to goals: the robot's own scans are the reference nodes"},
      {"localization.keyframe_spacing_m", &L::keyframe_spacing_m, 0.1, 5.0, "m",
       "one keyframe every this much travel"},
      {"localization.keyframes_max", &L::keyframes_max, 1, 100000, "", "at most this many"},
  };
  return kRows;
}

ParamRows<ExploreConfig> ExploreRows() {
  static const ParamRow<ExploreConfig> kRows[] = {
      {"explore.tau_max_m", &ExploreConfig::tau_max_m, 0.5, 60.0, "m",
       "the laser's range: the bubble's, the places' and the maps'"},
      {"explore.planner_frequency_hz", &ExploreConfig::planner_frequency_hz, 0.01, 50.0, "Hz",
       "the frontier peer's planner rate (explore_lite's)"},
      {"explore.sim_duration_s", &ExploreConfig::sim_duration_s, 1.0, 1e6, "s",
       "sim --mission explore: the run's limit"},
  };
  return kRows;
}

ParamRows<RosConfig> RosRows() {
  static const ParamRow<RosConfig> kRows[] = {
      {"ros.accept_cmd_vel", &RosConfig::accept_cmd_vel, 0, 0, "",
       "take /cmd_vel from ROS while there is no mission (off: never moves on a stray one)"},
      {"ros.cmd_vel_timeout_s", &RosConfig::cmd_vel_timeout_s, 0.05, 10.0, "s",
       "a /cmd_vel older than this stops the robot"},
  };
  return kRows;
}

ParamRows<SimConfig> SimRows() {
  static const ParamRow<SimConfig> kRows[] = {
      {"sim.duration_s", &SimConfig::duration_s, 0.02, 1e6, "s", "a sim run's length"},
      {"sim.laser_noise_stddev_m", &SimConfig::laser_noise_stddev_m, 0.0, 0.5, "m",
       "the simulated lasers' range noise"},
      {"sim.wheel_slip_stddev", &SimConfig::wheel_slip_stddev, 0.0, 0.5, "",
       "relative speed noise per wheel"},
      {"sim.gyro_noise_stddev_dps", &SimConfig::gyro_noise_stddev_dps, 0.0, 10.0, "deg/s",
       "white noise on the gyro's rate"},
      {"sim.gyro_bias_dps", &SimConfig::gyro_bias_dps, -10.0, 10.0, "deg/s", "the gyro's bias"},
  };
  return kRows;
}

ParamRows<DeviceConfig> DeviceRows() {
  using D = DeviceConfig;
  static const ParamRow<D> kRows[] = {
      {"devices.base.port", &D::base_port, 0, 0, "", "the Kobuki's serial port"},
      {"devices.lasers_enabled", &D::lasers_enabled, 0, 0, "",
       "false: a base-only robot (the safety task then needs no scan)"},
      {"devices.laser_front.port", &D::laser_front_port, 0, 0, "", "the front URG-04LX's port"},
      {"devices.laser_rear.port", &D::laser_rear_port, 0, 0, "", "the rear URG-04LX's port"},
      {"devices.camera.enabled", &D::camera_enabled, 0, 0, "", "the omnidirectional camera"},
      {"devices.camera.index", &D::camera_index, 0, 63, "", "its OpenCV device index"},
      {"devices.camera.center_x_px", &D::camera_center_x_px, -1.0, 10000.0, "px",
       "the mirror's centre in the raw image (< 0: found automatically)"},
      {"devices.camera.center_y_px", &D::camera_center_y_px, -1.0, 10000.0, "px",
       "(its y; < 0: automatic)"},
      {"devices.camera.radius_min_px", &D::camera_radius_min_px, -1.0, 10000.0, "px",
       "the mirror's radii (< 0: automatic)"},
      {"devices.camera.radius_max_px", &D::camera_radius_max_px, -1.0, 10000.0, "px",
       "(the outer one; < 0: automatic)"},
  };
  return kRows;
}

// Binds each row of `rows` to the struct `owner` returns from a Config, keys under `prefix`.
template <class S, class Owner>
void Mount(std::vector<ConfigField>* out, ParamRows<S> rows, Owner owner,
           const std::string& prefix = "") {
  for (const ParamRow<S>& row : rows) {
    ConfigField f;
    f.key = prefix + row.key;
    f.at = [owner, field = row.field](Config& c) {
      S& s = owner(c);
      return std::visit([&s](auto member) { return ConfigField::Ref(&(s.*member)); }, field);
    };
    f.lo = row.lo;
    f.hi = row.hi;
    f.scale = row.scale;
    f.unit = row.unit;
    f.doc = row.doc;
    out->push_back(std::move(f));
  }
}

ConfigField ControllerWord() {
  ConfigField f;
  f.key = "nav.controller";
  f.doc =
      "the drive row: the thesis's reactive navigator, the A* + DWA baseline, or a scripted "
      "rounded square without goals";
  f.words = {"reactive", "astar-dwa", "scripted"};
  f.get_word = [](const Config& c) { return std::string(ToString(c.nav.controller)); };
  f.set_word = [](Config& c, const std::string& w) {
    std::optional<NavControllerKind> kind = ParseNavController(w);
    if (kind) c.nav.controller = *kind;
    return kind.has_value();
  };
  return f;
}

ConfigField ExploreMethodWord() {
  ConfigField f;
  f.key = "explore.method";
  f.doc = "vantage points (thesis chapter 3) or the frontier peer (explore_lite)";
  f.words = {"vantage", "frontier"};
  f.get_word = [](const Config& c) { return std::string(ToString(c.explore.task.method)); };
  f.set_word = [](Config& c, const std::string& w) {
    std::optional<tasks::ExploreMethod> method = ParseExploreMethod(w);
    if (method) c.explore.task.method = *method;
    return method.has_value();
  };
  return f;
}

// nav.*: the controllers (thesis chapter 2, table 2.2) and the guide.
void MountNav(std::vector<ConfigField>* f) {
  f->push_back(ControllerWord());
  Mount(
      f, NavRows(), [](Config & c) -> auto& { return c.nav; });
  Mount(
      f, tasks::NavTaskParamRows(), [](Config & c) -> auto& { return c.nav.task; });
  Mount(
      f, algorithms::ReactiveParamRows(), [](Config & c) -> auto& { return c.nav.task.reactive; });
  Mount(
      f, algorithms::ArrivalParamRows(),
      [](Config & c) -> auto& { return c.nav.task.reactive.arrival; });
  Mount(
      f, algorithms::CoveringParamRows(),
      [](Config & c) -> auto& { return c.nav.task.reactive.covering; });
  Mount(
      f, algorithms::PotentialParamRows(),
      [](Config & c) -> auto& { return c.nav.task.reactive.potential; });
  Mount(
      f, algorithms::AstarDwaParamRows(), [](Config & c) -> auto& { return c.nav.task.astar_dwa; });
  Mount(
      f, algorithms::CostmapParamRows(),
      [](Config & c) -> auto& { return c.nav.task.astar_dwa.costmap; });
  Mount(
      f, algorithms::RouteGridParamRows(),
      [](Config & c) -> auto& { return c.nav.guide_task.grid; });
  Mount(
      f, tasks::GuideTaskParamRows(), [](Config & c) -> auto& { return c.nav.guide_task; });
}

// explore.*: exploration and its frontier peer (thesis chapter 3); places.*: appendix D.
void MountExploreAndPlaces(std::vector<ConfigField>* f) {
  f->push_back(ExploreMethodWord());
  Mount(
      f, ExploreRows(), [](Config & c) -> auto& { return c.explore; });
  Mount(
      f, tasks::ExploreTaskParamRows(), [](Config & c) -> auto& { return c.explore.task; });
  Mount(
      f, algorithms::BubbleParamRows(),
      [](Config & c) -> auto& { return c.explore.task.vantage.bubble; });
  Mount(
      f, algorithms::ViewParamRows(),
      [](Config & c) -> auto& { return c.explore.task.vantage.views; });
  Mount(
      f, algorithms::LocalParamRows(),
      [](Config & c) -> auto& { return c.explore.task.vantage.local; });
  Mount(
      f, algorithms::VantageParamRows(),
      [](Config & c) -> auto& { return c.explore.task.vantage; });
  Mount(
      f, algorithms::FrontierParamRows(),
      [](Config & c) -> auto& { return c.explore.task.frontier; });
  Mount(
      f, algorithms::ExploredMapParamRows(),
      [](Config & c) -> auto& { return c.explore.task.map; });
  Mount(
      f, algorithms::ScanMatchParamRows(),
      [](Config & c) -> auto& { return c.explore.task.map.match; }, "explore.");
  Mount(
      f, algorithms::PlaceDetectorParamRows(),
      [](Config & c) -> auto& { return c.places.learner.detector; });
  Mount(
      f, algorithms::PlaceMemoryParamRows(),
      [](Config & c) -> auto& { return c.places.learner.memory; });
  Mount(
      f, algorithms::VisibilityBoundaryParamRows(),
      [](Config & c) -> auto& { return c.places.learner.boundary; });
  Mount(
      f, algorithms::PlaceFeatureParamRows(),
      [](Config & c) -> auto& { return c.places.learner.detect_features; }, "places.");
  Mount(
      f, algorithms::PlaceFeatureParamRows(),
      [](Config & c) -> auto& { return c.places.learner.memory_features; }, "places.memory_");
}

std::vector<ConfigField> BuildFields() {
  std::vector<ConfigField> f;
  Mount(
      &f, ExecutiveRows(), [](Config & c) -> auto& { return c.executive; });
  Mount(
      &f, RecordRows(), [](Config & c) -> auto& { return c.record; });
  Mount(
      &f, RobotRows(), [](Config & c) -> auto& { return c.robot; });
  Mount(
      &f, algorithms::WheelOdometryParamRows(), [](Config & c) -> auto& { return c.odometry; });
  Mount(
      &f, algorithms::GovernorParamRows(), [](Config & c) -> auto& { return c.governor; });
  Mount(
      &f, tasks::ScriptedDriveParamRows(), [](Config & c) -> auto& { return c.drive; });
  MountNav(&f);
  Mount(
      &f, LocalizationRows(), [](Config & c) -> auto& { return c.localization; });
  Mount(
      &f, algorithms::PoseEkfParamRows(), [](Config & c) -> auto& { return c.localization.ekf; });
  MountExploreAndPlaces(&f);
  Mount(
      &f, RosRows(), [](Config & c) -> auto& { return c.ros; });
  Mount(
      &f, SimRows(), [](Config & c) -> auto& { return c.sim; });
  Mount(
      &f, DeviceRows(), [](Config & c) -> auto& { return c.devices; });
  // Grouped by section, in the order the sections first appear (places.frame_spacing_m is the
  // explore task's, but a places key).
  std::vector<std::string> sections;
  auto rank = [&sections](const ConfigField& field) {
    const std::string section = ConfigSection(field.key);
    auto it = std::find(sections.begin(), sections.end(), section);
    if (it == sections.end()) it = sections.insert(sections.end(), section);
    return it - sections.begin();
  };
  for (const ConfigField& field : f) rank(field);
  std::stable_sort(f.begin(), f.end(), [&rank](const ConfigField& a, const ConfigField& b) {
    return rank(a) < rank(b);
  });
  return f;
}

}  // namespace

const std::vector<ConfigField>& ConfigFields() {
  static const std::vector<ConfigField> kFields = BuildFields();
  return kFields;
}

}  // namespace toponav::app
