#include "exec/app/config/config_reader.h"

#include <sstream>

namespace toponav::app {

YAML::Node ConfigReader::Find(const std::string& key) {
  // Const lookups only: operator[] on a non-const node inserts, and assignment between nodes
  // copies values; reset() rebinds.
  YAML::Node node;
  node.reset(root_);
  std::stringstream parts(key);
  std::string part;
  std::string prefix;
  while (std::getline(parts, part, '.')) {
    prefix += (prefix.empty() ? "" : ".") + part;
    used_.insert(prefix);
    const YAML::Node& current = node;
    if (!current.IsMap() || !current[part]) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(current[part]);
  }
  return node;
}

std::string ConfigReader::Where(const std::string& key) {
  YAML::Node node = Find(key);
  std::string where = file_;
  if (node.IsDefined()) where += ":" + std::to_string(node.Mark().line + 1);
  return where + ": key '" + key + "'";
}

void ConfigReader::Error(const std::string& key, const std::string& what) {
  errors_.push_back(Where(key) + " " + what);
}

void ConfigReader::Int(const std::string& key, int* value, int lo, int hi) {
  YAML::Node node = Find(key);
  if (!node.IsDefined()) return;
  int v = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, v)) {
    return Error(key,
                 "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  if (v < lo || v > hi) {
    return Error(key, "= " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
  }
  *value = v;
}

void ConfigReader::Double(const std::string& key, double* value, double lo, double hi) {
  YAML::Node node = Find(key);
  if (!node.IsDefined()) return;
  double v = 0.0;
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || v != v) {
    return Error(key, "must be a number in " + range.str());
  }
  if (v < lo || v > hi) {
    std::ostringstream got;
    got << v;
    return Error(key, "= " + got.str() + " is out of range " + range.str());
  }
  *value = v;
}

void ConfigReader::Bool(const std::string& key, bool* value) {
  YAML::Node node = Find(key);
  if (!node.IsDefined()) return;
  bool v = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v)) {
    return Error(key, "must be true or false");
  }
  *value = v;
}

void ConfigReader::UInt64(const std::string& key, uint64_t* value) {
  YAML::Node node = Find(key);
  if (!node.IsDefined()) return;
  unsigned long long v = 0;
  if (!node.IsScalar() || node.Scalar().find('-') != std::string::npos ||
      !YAML::convert<unsigned long long>::decode(node, v)) {
    return Error(key, "must be an unsigned integer in [0, 2^64)");
  }
  *value = v;
}

void ConfigReader::String(const std::string& key, std::string* value) {
  YAML::Node node = Find(key);
  if (!node.IsDefined()) return;
  if (!node.IsScalar()) return Error(key, "must be a string");
  *value = node.Scalar();
}

std::vector<std::string> ConfigReader::MapKeys(const std::string& key) {
  YAML::Node node = Find(key);
  std::vector<std::string> keys;
  if (!node.IsDefined()) return keys;
  if (!node.IsMap()) {
    Error(key, "must be a map");
    return keys;
  }
  for (const auto& kv : node) {
    // A key that is not a scalar (YAML's "? [a, b]" complex keys) names no setting.
    if (!kv.first.IsScalar()) {
      errors_.push_back(file_ + ":" + std::to_string(kv.first.Mark().line + 1) + ": key under '" +
                        key + "' is not a name");
      continue;
    }
    keys.push_back(kv.first.Scalar());
  }
  return keys;
}

void ConfigReader::CollectKeys(const YAML::Node& node, const std::string& prefix) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {
      errors_.push_back(file_ + ":" + std::to_string(kv.first.Mark().line + 1) +
                        ": a key that is not a name" +
                        (prefix.empty() ? "" : " under '" + prefix + "'"));
      continue;
    }
    const std::string key = (prefix.empty() ? "" : prefix + ".") + kv.first.Scalar();
    if (used_.count(key) == 0) {
      errors_.push_back(file_ + ":" + std::to_string(kv.first.Mark().line + 1) + ": unknown key '" +
                        key + "'");
      continue;
    }
    CollectKeys(kv.second, key);
  }
}

void ConfigReader::ReportUnknownKeys() { CollectKeys(root_, ""); }

}  // namespace toponav::app
