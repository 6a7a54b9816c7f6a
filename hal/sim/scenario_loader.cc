#include "hal/sim/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "exec/input_file.h"

namespace toponav::hal::sim {
namespace {

struct Ctx {
  std::string file;
  std::string error;
  bool Fail(const YAML::Node& n, const std::string& key, const std::string& what) {
    if (error.empty()) {
      error = file + ":" + std::to_string(n.Mark().line + 1) + ": key '" + key + "' " + what;
    }
    return false;
  }
  bool Keys(const YAML::Node& n, const std::string& key, const std::set<std::string>& allowed) {
    if (!n.IsMap()) return Fail(n, key, "must be a map");
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) return Fail(kv.first, key, "has a key that is not a name");
      const std::string k = kv.first.Scalar();
      if (allowed.count(k) == 0)
        return Fail(kv.first, key.empty() ? k : key + "." + k, "is unknown");
    }
    return true;
  }
  bool Number(const YAML::Node& n, const std::string& key, double* v, double lo, double hi) {
    double d = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, d) || !std::isfinite(d)) {
      return Fail(n, key, "must be a number");
    }
    if (d < lo || d > hi) {
      return Fail(n, key,
                  "= " + n.Scalar() + " is out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
    }
    *v = d;
    return true;
  }
  bool Pose(const YAML::Node& n, const std::string& key, algorithms::Pose2d* p) {
    if (!Keys(n, key, {"x", "y", "yaw"})) return false;
    if (!n["x"] || !n["y"]) return Fail(n, key, "needs x and y");
    if (!Number(n["x"], key + ".x", &p->x_m, -1e5, 1e5)) return false;
    if (!Number(n["y"], key + ".y", &p->y_m, -1e5, 1e5)) return false;
    p->yaw_rad = 0.0;
    return !n["yaw"] || Number(n["yaw"], key + ".yaw", &p->yaw_rad, -10.0, 10.0);
  }
};

bool ReadObstacle(Ctx& c, const YAML::Node& n, const std::string& key, SimObstacle* o) {
  if (!c.Keys(n, key, {"appear_s", "circle", "polygon"})) return false;
  if (n["appear_s"] && !c.Number(n["appear_s"], key + ".appear_s", &o->appear_s, 0, 1e6))
    return false;
  if (n["circle"]) {
    const YAML::Node ci = n["circle"];
    if (!c.Keys(ci, key + ".circle", {"x", "y", "r"}) || !ci["x"] || !ci["y"] || !ci["r"]) {
      return c.Fail(ci, key + ".circle", "needs x, y and r");
    }
    o->circle = true;
    return c.Number(ci["x"], key + ".circle.x", &o->x_m, -1e5, 1e5) &&
           c.Number(ci["y"], key + ".circle.y", &o->y_m, -1e5, 1e5) &&
           c.Number(ci["r"], key + ".circle.r", &o->r_m, 0.01, 100);
  }
  if (n["polygon"]) {
    const YAML::Node pg = n["polygon"];
    if (!pg.IsSequence() || pg.size() < 3)
      return c.Fail(pg, key + ".polygon", "needs 3 or more [x, y]");
    o->circle = false;
    for (size_t i = 0; i < pg.size(); ++i) {
      const std::string k = key + ".polygon[" + std::to_string(i) + "]";
      if (!pg[i].IsSequence() || pg[i].size() != 2) return c.Fail(pg[i], k, "must be [x, y]");
      algorithms::Pose2d v;
      if (!c.Number(pg[i][0], k, &v.x_m, -1e5, 1e5) || !c.Number(pg[i][1], k, &v.y_m, -1e5, 1e5)) {
        return false;
      }
      o->polygon.push_back(v);
    }
    return true;
  }
  return c.Fail(n, key, "needs a circle or a polygon");
}

bool ReadFault(Ctx& c, const YAML::Node& n, const std::string& key, SimFault* f) {
  if (!c.Keys(n, key, {"at_s", "device", "kind", "duration_s", "bytes"})) return false;
  if (!n["at_s"] || !n["device"] || !n["kind"])
    return c.Fail(n, key, "needs at_s, device and kind");
  if (!c.Number(n["at_s"], key + ".at_s", &f->at_s, 0, 1e6)) return false;
  const std::string device = n["device"].Scalar();
  if (device == "base")
    f->device = SimFault::Device::kBase;
  else if (device == "laser_front")
    f->device = SimFault::Device::kLaserFront;
  else if (device == "laser_rear")
    f->device = SimFault::Device::kLaserRear;
  else
    return c.Fail(n["device"], key + ".device", "must be base, laser_front or laser_rear");
  const std::string kind = n["kind"].Scalar();
  if (kind == "dropout")
    f->kind = SimFault::Kind::kDropout;
  else if (kind == "unplug")
    f->kind = SimFault::Kind::kUnplug;
  else if (kind == "corrupt")
    f->kind = SimFault::Kind::kCorrupt;
  else
    return c.Fail(n["kind"], key + ".kind", "must be dropout, unplug or corrupt");
  if (f->kind == SimFault::Kind::kCorrupt) {
    double bytes = 0;
    if (!n["bytes"] || !c.Number(n["bytes"], key + ".bytes", &bytes, 1, 65536)) {
      return c.Fail(n, key + ".bytes", "is required for corrupt (1..65536)");
    }
    f->bytes = static_cast<int>(bytes);
    return true;
  }
  if (!n["duration_s"]) return c.Fail(n, key + ".duration_s", "is required for " + kind);
  return c.Number(n["duration_s"], key + ".duration_s", &f->duration_s, 0.0, 1e6);
}

// Reads `path` (a `what` file) into *root, or says why with the file and line.
exec::Status LoadYaml(const std::string& path, const std::string& what, YAML::Node* root) {
  std::string text;
  if (exec::Status st = exec::ReadTextFile(path, what, &text); !st.ok()) return st;
  try {
    *root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return exec::Status::Error(path + ":" + std::to_string(e.mark.line + 1) +
                               ": YAML syntax error: " + e.msg);
  }
  return exec::Status::Ok();
}

}  // namespace

exec::Status LoadGoalList(const std::string& path, std::vector<algorithms::Pose2d>* goals) {
  YAML::Node root;
  if (exec::Status st = LoadYaml(path, "goals", &root); !st.ok()) return st;
  Ctx c{path, ""};
  goals->clear();
  if (!c.Keys(root, "", {"goals"})) return exec::Status::Error(c.error);
  const YAML::Node g = root["goals"];
  if (!g || !g.IsSequence() || g.size() == 0) {
    c.Fail(g ? g : root, "goals", "must be a list of at least one {x, y, yaw}");
    return exec::Status::Error(c.error);
  }
  for (size_t i = 0; i < g.size(); ++i) {
    algorithms::Pose2d p;
    if (!c.Pose(g[i], "goals[" + std::to_string(i) + "]", &p)) return exec::Status::Error(c.error);
    goals->push_back(p);
  }
  return exec::Status::Ok();
}

bool ReadMission(Ctx& c, const YAML::Node& n, const std::filesystem::path& folder,
                 ScenarioMission* m) {
  if (!c.Keys(n, "mission", {"kind", "save_map", "map", "goals", "route_to", "map_start"})) {
    return false;
  }
  m->present = true;
  auto text = [&](const char* key, std::string* out, bool resolve) {
    const YAML::Node v = n[key];
    if (!v) return true;
    if (!v.IsScalar() || v.Scalar().empty()) {
      return c.Fail(v, std::string("mission.") + key, "must be a file path");
    }
    const std::filesystem::path p(v.Scalar());
    *out = (resolve && !p.is_absolute() ? folder / p : p).string();
    return true;
  };
  if (!text("kind", &m->kind, false) || !text("save_map", &m->save_map, false) ||
      !text("map", &m->map, true) || !text("goals", &m->goals, true)) {
    return false;
  }
  if (n["route_to"]) {
    if (!c.Pose(n["route_to"], "mission.route_to", &m->route_to)) return false;
    m->has_route_to = true;
  }
  if (n["map_start"]) {
    if (!c.Pose(n["map_start"], "mission.map_start", &m->map_start)) return false;
    m->has_map_start = true;
  }
  if (m->kind == "explore") {
    if (!m->map.empty() || !m->goals.empty() || m->has_route_to || m->has_map_start) {
      return c.Fail(n, "mission", "of kind explore takes only save_map");
    }
    return true;
  }
  if (m->kind == "map") {
    if (m->map.empty()) return c.Fail(n, "mission", "of kind map needs map (a map file)");
    if (m->goals.empty() == !m->has_route_to) {
      return c.Fail(n, "mission", "of kind map needs goals (a goal list file) or route_to");
    }
    if (!m->save_map.empty()) return c.Fail(n, "mission.save_map", "is for kind explore");
    return true;
  }
  return c.Fail(n["kind"] ? n["kind"] : n, "mission.kind", "must be explore or map");
}

exec::Status LoadScenario(const std::string& path, Scenario* s) {
  YAML::Node root;
  if (exec::Status st = LoadYaml(path, "scenario", &root); !st.ok()) return st;
  Ctx c{path, ""};
  *s = Scenario{};
  s->source = path;
  if (!c.Keys(root, "",
              {"world", "resolution_m", "start", "goals", "obstacles", "faults", "time_limit_s",
               "seed", "route_to", "mission"})) {
    return exec::Status::Error(c.error);
  }
  if (!root["world"] || !root["world"].IsScalar()) {
    c.Fail(root, "world", "is required (a .yaml, .map or .world path)");
    return exec::Status::Error(c.error);
  }
  const std::filesystem::path w(root["world"].Scalar());
  s->world_path = (w.is_absolute() ? w : std::filesystem::path(path).parent_path() / w).string();
  bool ok = true;
  if (root["resolution_m"])
    ok = ok && c.Number(root["resolution_m"], "resolution_m", &s->resolution_m, 0.001, 10);
  if (root["start"]) ok = ok && c.Pose(root["start"], "start", &s->start);
  if (root["route_to"]) {
    // Routing needs the topological map an exploration saved; the old form surveyed one from the
    // simulator's ground truth.
    c.Fail(root["route_to"], "route_to",
           "routes over a saved map: give it as mission: {kind: map, map: M.tpm, route_to: "
           "{x, y, yaw}} with a map saved by --mission explore --save-map M.tpm");
    return exec::Status::Error(c.error);
  }
  if (root["mission"]) {
    ok = ok &&
         ReadMission(c, root["mission"], std::filesystem::path(path).parent_path(), &s->mission);
  }
  if (root["time_limit_s"])
    ok = ok && c.Number(root["time_limit_s"], "time_limit_s", &s->time_limit_s, 0.1, 1e6);
  if (root["seed"]) {
    unsigned long long seed = 0;
    if (!root["seed"].IsScalar() ||
        !YAML::convert<unsigned long long>::decode(root["seed"], seed) ||
        root["seed"].Scalar().find('-') != std::string::npos) {
      ok = c.Fail(root["seed"], "seed", "must be an unsigned integer");
    }
    s->seed = seed;
    s->has_seed = true;
  }
  auto seq = [&](const char* key) {
    const YAML::Node n = root[key];
    if (n && !n.IsSequence()) return c.Fail(n, key, "must be a list"), YAML::Node();
    return n;
  };
  if (const YAML::Node g = seq("goals"); ok && g) {
    for (size_t i = 0; ok && i < g.size(); ++i) {
      algorithms::Pose2d p;
      ok = c.Pose(g[i], "goals[" + std::to_string(i) + "]", &p);
      s->goals.push_back(p);
    }
  }
  if (const YAML::Node o = seq("obstacles"); ok && o) {
    for (size_t i = 0; ok && i < o.size(); ++i) {
      SimObstacle ob;
      ok = ReadObstacle(c, o[i], "obstacles[" + std::to_string(i) + "]", &ob);
      s->obstacles.push_back(ob);
    }
  }
  if (const YAML::Node f = seq("faults"); ok && f) {
    for (size_t i = 0; ok && i < f.size(); ++i) {
      SimFault fault;
      ok = ReadFault(c, f[i], "faults[" + std::to_string(i) + "]", &fault);
      s->faults.push_back(fault);
    }
  }
  if (!c.error.empty()) return exec::Status::Error(c.error);
  return exec::Status::Ok();
}

exec::Status CheckScenarioAgainstWorld(const Scenario& s, const hal::sim::World& world,
                                       double robot_radius_m) {
  // Obstacles there from the start count as walls; later ones may cover a goal on purpose (the
  // goal then fails at run time with its reason).
  algorithms::OccupancyGrid g = world.grid;
  for (const hal::sim::SimObstacle& o : s.obstacles) {
    if (o.appear_s > 0.0) continue;
    if (o.circle) {
      g.FillDisk(o.x_m, o.y_m, o.r_m);
    } else {
      g.FillPolygon(o.polygon);
    }
  }
  auto check = [&](const algorithms::Pose2d& p, const std::string& what) -> exec::Status {
    if (!g.InBounds(g.CellX(p.x_m), g.CellY(p.y_m))) {
      return exec::Status::Error(s.source + ": " + what + " (" + std::to_string(p.x_m) + ", " +
                                 std::to_string(p.y_m) + ") is outside the world " + world.source);
    }
    if (g.DiskOverlaps(p.x_m, p.y_m, robot_radius_m)) {
      return exec::Status::Error(s.source + ": " + what + " (" + std::to_string(p.x_m) + ", " +
                                 std::to_string(p.y_m) + ") is inside an obstacle of " +
                                 world.source + " or of the scenario");
    }
    return exec::Status::Ok();
  };
  if (exec::Status st = check(s.start, "start"); !st.ok()) return st;
  if (s.has_route_to) {
    if (exec::Status st = check(s.route_to, "route_to"); !st.ok()) return st;
  }
  for (size_t i = 0; i < s.goals.size(); ++i) {
    if (exec::Status st = check(s.goals[i], "goals[" + std::to_string(i) + "]"); !st.ok())
      return st;
  }
  return exec::Status::Ok();
}

}  // namespace toponav::hal::sim
