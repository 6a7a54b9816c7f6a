// Parameter tables: the configurable quantities of a params struct, declared beside the struct
// that owns them (as PX4's module.yaml and ArduPilot's AP_GROUPINFO sit beside their modules).
// A row names the config key, the field, the allowed range in the key's unit, the unit and one
// line of documentation; the field's default is the struct's member initializer, the only one.
// The configuration (exec/app/config/config_fields.h) mounts each table on the instance the robot
// runs, reads YAML through it, lists the keys and generates docs/configuration.md from it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <variant>

namespace toponav::algorithms {

// Degrees in a key, radians in the field (ParamRow::scale).
inline constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

template <class S>
struct ParamRow {
  // size_t fields (counts, capacities) and uint64_t (a seed) are one type here.
  static_assert(std::is_same_v<size_t, uint64_t>);
  using Field = std::variant<double S::*, int S::*, bool S::*, size_t S::*, std::string S::*>;
  const char* key;  // the full config key, "nav.delta_p_m"
  Field field;
  double lo = 0.0;  // allowed range of the key's value (numbers only)
  double hi = 0.0;
  const char* unit = "";
  const char* doc = "";
  double scale = 1.0;  // field = key value * scale (kRadPerDeg for a key in degrees)
};

template <class S>
using ParamRows = std::span<const ParamRow<S>>;

}  // namespace toponav::algorithms
