// The key tables (config_fields.h): every key read, listed and documented from one row.
#include "exec/app/config/config_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "exec/app/stack/task_params.h"

namespace toponav::app {
namespace {

// "a.b.c: v" as nested YAML maps.
std::string NestedYaml(const std::string& key, const std::string& value) {
  std::string yaml;
  std::string indent;
  size_t start = 0;
  for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    yaml += indent + key.substr(start, dot - start) + ":\n";
    indent += "  ";
    start = dot + 1;
  }
  return yaml + indent + key.substr(start) + ": " + value + "\n";
}

// A value of `field` other than its default, in range, that the rules between keys accept (a
// step of 1 % towards the far end of its range).
std::string OtherValue(const ConfigField& field, const Config& defaults) {
  if (!field.words.empty()) {
    const std::string now = field.get_word(defaults);
    return field.words[0] == now ? field.words[1] : field.words[0];
  }
  const std::string now = FieldValueText(field, defaults);
  if (now == "true" || now == "false") return now == "true" ? "false" : "true";
  if (field.lo == 0.0 && field.hi == 0.0) return "/tmp/other";  // a string
  if (field.hi > 2147483647.0) return "12345";                  // the seed
  const double v = std::stod(now);
  const double to = v < field.hi ? field.hi : field.lo;
  double other = v + 0.01 * (to - v);
  if (now.find_first_of(".e") == std::string::npos) {  // an integer: one step
    other = v + (to > v ? 1.0 : -1.0);
    return std::to_string(static_cast<long long>(other));
  }
  std::ostringstream text;
  text.precision(12);
  text << other;
  return text.str();
}

TEST(ConfigFieldsTest, EveryKeyIsOneRowWithItsDefaultInRangeAndItsUnitInItsName) {
  const Config defaults;
  std::set<std::string> keys;
  for (const ConfigField& f : ConfigFields()) {
    EXPECT_TRUE(keys.insert(f.key).second) << "twice: " << f.key;
    EXPECT_FALSE(f.doc.empty()) << f.key;
    const std::string value = FieldValueText(f, defaults);
    if (f.words.empty() && f.hi > f.lo && f.hi <= 2147483647.0) {
      EXPECT_GE(std::stod(value), f.lo) << f.key;
      EXPECT_LE(std::stod(value), f.hi) << f.key;
    }
    for (const auto& [suffix, unit] : {std::pair{"_m", "m"},
                                       {"_s", "s"},
                                       {"_deg", "deg"},
                                       {"_rad", "rad"},
                                       {"_ms", "ms"},
                                       {"_px", "px"}}) {
      // "_per_s" is a rate: "kB/s", "m^2/s".
      const bool rate = f.key.ends_with(std::string("_per") + suffix);
      // places.tau_m is the thesis's symbol (the mean test), not metres.
      if (f.key.ends_with(suffix) && !rate && f.key != "places.tau_m") {
        EXPECT_EQ(f.unit, unit) << f.key;
      }
      if (rate) {
        EXPECT_TRUE(f.unit.ends_with(std::string("/") + unit)) << f.key;
      }
    }
  }
  EXPECT_GE(keys.size(), 150u);
}

// Each key, set alone to another value, reads back as that value and leaves every other key at
// its default: the row's field is the one the key names, and no two rows share a field.
TEST(ConfigFieldsTest, EveryKeyRoundTripsAloneThroughTheReader) {
  const Config defaults;
  for (const ConfigField& f : ConfigFields()) {
    const std::string other = OtherValue(f, defaults);
    Config c;
    const exec::Status s = ParseConfig(NestedYaml(f.key, other), "t.yaml", &c);
    ASSERT_TRUE(s.ok()) << f.key << " = " << other << ": " << s.message();
    const std::string back = FieldValueText(f, c);
    if (f.words.empty() && f.hi > f.lo && f.hi <= 2147483647.0) {
      EXPECT_NEAR(std::stod(back), std::stod(other), 1e-9 * std::abs(std::stod(other)) + 1e-12)
          << f.key;
    } else {
      EXPECT_EQ(back, other) << f.key;
    }
    EXPECT_NE(back, FieldValueText(f, defaults)) << f.key;
    for (const ConfigField& g : ConfigFields()) {
      if (g.key != f.key) {
        EXPECT_EQ(FieldValueText(g, c), FieldValueText(g, defaults)) << f.key << ": " << g.key;
      }
    }
  }
}

TEST(ConfigFieldsTest, AKeyInDegreesIsRadiansInItsField) {
  Config c;
  ASSERT_TRUE(ParseConfig("explore:\n  tau_d_deg: 30\n", "t.yaml", &c).ok());
  EXPECT_DOUBLE_EQ(c.explore.task.vantage.views.tau_d_rad, 30.0 * algorithms::kRadPerDeg);
  EXPECT_DOUBLE_EQ(Config{}.explore.task.vantage.views.tau_d_rad, 45.0 * algorithms::kRadPerDeg);
}

// One default per quantity: what a test or bench builds from the algorithm's own struct is what
// the robot runs (the defaults differed before: nav.delta_p_m 0.03 against 0.05, places.tau_r
// 0.08 against 1.0, five of the detector's thresholds).
TEST(ConfigFieldsTest, AnAlgorithmsDefaultParamsAreTheRobots) {
  const Config c;
  const PlacesParams robot = PlacesParamsFrom(c);
  const algorithms::PlaceDetectorParams plain;
  EXPECT_EQ(robot.detector.tau_c, plain.tau_c);
  EXPECT_EQ(robot.detector.tau_m, plain.tau_m);
  EXPECT_EQ(robot.detector.tau_w, plain.tau_w);
  EXPECT_EQ(robot.detector.tau_n, plain.tau_n);
  EXPECT_EQ(robot.detector.tau_p, plain.tau_p);
  EXPECT_EQ(robot.memory.tau_r, algorithms::PlaceMemoryParams{}.tau_r);
  EXPECT_EQ(robot.boundary.tau_v, algorithms::VisibilityBoundaryParams{}.tau_v);
  const tasks::NavTaskParams nav = NavParamsFrom(c, {}, DriveKind::kReactive, exec::TaskSpec{});
  EXPECT_EQ(nav.reactive.delta_p_m, algorithms::ReactiveParams{}.delta_p_m);
  EXPECT_EQ(nav.reactive.delta_p_m, 0.03);
}

TEST(ConfigFieldsTest, ChoiceKeysAreParsedToTheirEnums) {
  Config c;
  ASSERT_TRUE(ParseConfig("explore:\n  method: frontier\n", "t.yaml", &c).ok());
  EXPECT_EQ(c.explore.task.method, tasks::ExploreMethod::kFrontier);
  const exec::Status s = ParseConfig("\nexplore:\n  method: spiral\n", "t.yaml", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("t.yaml:3: key 'explore.method' 'spiral' is not one of vantage or "
                             "frontier"),
            std::string::npos)
      << s.message();
}

// docs/configuration.md is the generator's output (regenerate it with
// `build/toponav check-config --list-keys --markdown > docs/configuration.md`).
TEST(ConfigFieldsTest, TheConfigurationPageIsGeneratedFromTheTables) {
  std::ifstream in(TOPONAV_SOURCE_DIR "/docs/configuration.md");
  ASSERT_TRUE(in.good());
  std::stringstream page;
  page << in.rdbuf();
  EXPECT_TRUE(page.str() == FormatConfigKeys(true))
      << "docs/configuration.md is stale: regenerate it (see above)";
}

}  // namespace
}  // namespace toponav::app
