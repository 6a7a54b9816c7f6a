#include "exec/app/config/config.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "exec/app/config/config_fields.h"
#include "exec/app/config/config_reader.h"
#include "exec/input_file.h"

namespace toponav::app {
namespace {

void ReadTaskOverrides(ConfigReader& r, Config* c) {
  for (const std::string& name : r.MapKeys("tasks")) {
    exec::TaskSpec spec;
    spec.name = name;
    spec.period_ms = -1;  // -1: keep the built-in value
    spec.offset_ms = -1;
    spec.budget_us = -1;
    const std::string k = "tasks." + name;
    r.Int(k + ".period_ms", &spec.period_ms, 1, 600000);
    r.Int(k + ".offset_ms", &spec.offset_ms, 0, 600000);
    r.Int(k + ".budget_us", &spec.budget_us, 1, 10000000);
    std::string criticality;
    std::string overload;
    r.String(k + ".criticality", &criticality);
    r.String(k + ".overload", &overload);
    // Encode "not given" as the name being absent from the text fields below.
    spec.criticality = exec::Criticality::kNormal;
    spec.overload = exec::OverloadPolicy::kRunLate;
    if (!criticality.empty()) {
      auto parsed = exec::ParseCriticality(criticality);
      if (!parsed)
        r.Error(k + ".criticality", "must be one of critical, normal, background");
      else
        spec.criticality = *parsed;
    }
    if (!overload.empty()) {
      auto parsed = exec::ParseOverloadPolicy(overload);
      if (!parsed)
        r.Error(k + ".overload", "must be one of run_late, skip_next, degrade");
      else
        spec.overload = *parsed;
    }
    c->task_overrides[name] = spec;
    c->task_override_text[name] = {criticality, overload};
    c->task_override_where[name] = r.Where(k);
  }
}

void ReadField(ConfigReader& r, const ConfigField& f, Config* c) {
  if (!f.words.empty()) {
    std::string word = f.get_word(*c);
    r.String(f.key, &word);
    if (!f.set_word(*c, word)) r.Error(f.key, "'" + word + "' is not one of " + FieldRangeText(f));
    return;
  }
  std::visit(Overloaded{
                 [&](double* v) {
                   // Only a value given replaces the default (no round trip through the unit).
                   double given = std::numeric_limits<double>::quiet_NaN();
                   r.Double(f.key, &given, f.lo, f.hi);
                   if (!std::isnan(given)) *v = given * f.scale;
                 },
                 [&](int* v) { r.Int(f.key, v, static_cast<int>(f.lo), static_cast<int>(f.hi)); },
                 [&](bool* v) { r.Bool(f.key, v); },
                 [&](size_t* v) {
                   if (f.hi > 2147483647.0) return r.UInt64(f.key, v);
                   int given = static_cast<int>(*v);
                   r.Int(f.key, &given, static_cast<int>(f.lo), static_cast<int>(f.hi));
                   *v = static_cast<size_t>(given);
                 },
                 [&](std::string* v) { r.String(f.key, v); },
             },
             f.at(*c));
}

// The rules between keys, after every key was read.
void CheckBetweenKeys(ConfigReader& r, const Config& c) {
  const algorithms::RouteGridParams& guide = c.nav.guide_task.grid;
  if (guide.size_m / guide.cell_m > 2000.0) {
    // 38 bytes a cell: 2000 x 2000 cells is 152 MB.
    r.Error("nav.guide_size_m", "over 2000 cells of nav.guide_cell_m a side (" +
                                    std::to_string(guide.size_m / guide.cell_m) + ")");
  }
  const algorithms::LocalParams& local = c.explore.task.vantage.local;
  if (local.tau_p_m >= local.tau_s_m) {
    r.Error("explore.tau_p_m",
            "must be below explore.tau_s_m (section 3.5.1: else no direction is feasible)");
  }
  if (local.eps_minus_rad > local.eps_plus_rad) {
    r.Error("explore.eps_minus_deg", "must not exceed explore.eps_plus_deg");
  }
  if (local.tau_l_rad > local.tau_u_rad) {
    r.Error("explore.tau_l_deg", "must not exceed explore.tau_u_deg");
  }
  const algorithms::FrontierParams& frontier = c.explore.task.frontier;
  if (frontier.grid_side_m / frontier.cell_m > 4000.0) {
    r.Error("explore.grid_size_m", "over 4000 cells of explore.grid_cell_m a side (" +
                                       std::to_string(frontier.grid_side_m / frontier.cell_m) +
                                       ")");
  }
  const algorithms::PlaceDetectorParams& detector = c.places.learner.detector;
  if (detector.min_mean > detector.max_mean) {
    r.Error("places.min_mean", "must not exceed places.max_mean");
  }
}

}  // namespace

exec::Status ParseConfig(const std::string& text, const std::string& name, Config* c) {
  if (exec::Status s = exec::CheckNoNulBytes(text, name); !s.ok()) return s;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return exec::Status::Error(name + ":" + std::to_string(e.mark.line + 1) +
                               ": YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) return exec::Status::Error(name + ": the top level must be a map");
  c->source = name;
  c->text = text;
  ConfigReader r(name, root);
  try {
    for (const ConfigField& field : ConfigFields()) ReadField(r, field, c);
    CheckBetweenKeys(r, *c);
    ReadTaskOverrides(r, c);
    r.ReportUnknownKeys();
  } catch (const YAML::Exception& e) {
    // The readers check types before converting; this is the net under them (found by
    // fuzzing: a complex key once got here).
    return exec::Status::Error(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (r.errors().empty()) return exec::Status::Ok();
  std::string message;
  for (const std::string& e : r.errors()) message += (message.empty() ? "" : "\n") + e;
  return exec::Status::Error(message);
}

exec::Status LoadConfig(const std::string& path, Config* config) {
  if (exec::Status s = exec::CheckInputFile(path, "config"); !s.ok()) return s;
  std::ifstream in(path);
  if (!in) return exec::Status::Error(path + ": cannot read config file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseConfig(text.str(), path, config);
}

namespace {
// Indexed by NavControllerKind.
constexpr const char* kControllerNames[] = {"reactive", "astar-dwa", "scripted"};
}  // namespace

const char* ToString(NavControllerKind kind) { return kControllerNames[static_cast<size_t>(kind)]; }

const char* ToString(tasks::ExploreMethod method) {
  return method == tasks::ExploreMethod::kFrontier ? "frontier" : "vantage";
}

std::optional<tasks::ExploreMethod> ParseExploreMethod(std::string_view text) {
  if (text == "vantage") return tasks::ExploreMethod::kVantage;
  if (text == "frontier") return tasks::ExploreMethod::kFrontier;
  return std::nullopt;
}

std::optional<NavControllerKind> ParseNavController(std::string_view text) {
  for (NavControllerKind k :
       {NavControllerKind::kReactive, NavControllerKind::kAstarDwa, NavControllerKind::kScripted}) {
    if (text == ToString(k)) return k;
  }
  return std::nullopt;
}

}  // namespace toponav::app
