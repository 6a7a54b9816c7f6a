// Every config key, bound to its field in Config: the tables beside the tasks' and algorithms'
// parameter structs (algorithms/param_table.h), mounted on the instances the robot runs, and the
// config's own for what no algorithm owns (the executive, the devices, the simulator). One list
// drives the reader (config.cc), `toponav check-config --list-keys` and docs/configuration.md.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "exec/app/config/config.h"

namespace toponav::app {

struct ConfigField {
  using Ref = std::variant<double*, int*, bool*, size_t*, std::string*>;
  std::string key;
  std::function<Ref(Config&)> at;  // the field in a Config (not for words)
  double lo = 0.0;                 // the key's range (numbers), in its unit
  double hi = 0.0;
  double scale = 1.0;  // field = key value * scale
  std::string unit;
  std::string doc;
  // A key whose value is one of a few words (nav.controller, explore.method).
  std::vector<std::string> words;
  std::function<std::string(const Config&)> get_word;
  std::function<bool(Config&, const std::string&)> set_word;
};

// std::visit over a ConfigField::Ref with one lambda per field type.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// The section a key belongs to: "nav" for "nav.tau_c_m".
inline std::string ConfigSection(const std::string& key) { return key.substr(0, key.find('.')); }

// In the order of docs/configuration.md (by section).
const std::vector<ConfigField>& ConfigFields();

// The value of `field` in `config` as YAML text ("0.4", "true", "/dev/kobuki", "reactive").
std::string FieldValueText(const ConfigField& field, const Config& config);
// "[0.01, 2]", "true or false", "a string", "reactive, astar-dwa or scripted".
std::string FieldRangeText(const ConfigField& field);

// Every key with its default, range, unit and doc: a plain table, or (markdown) the page
// docs/configuration.md.
std::string FormatConfigKeys(bool markdown);

}  // namespace toponav::app
