// Reads a YAML tree into typed fields with range checks, remembering which keys were used so
// that unknown keys can be reported. Every message names the file, the line and the full key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace toponav::app {

class ConfigReader {
 public:
  ConfigReader(std::string file, YAML::Node root) : file_(std::move(file)), root_(root) {}

  // Reads `key` (dot separated) into *value if present; out-of-range or mistyped values add an
  // error naming the key and the allowed range.
  void Int(const std::string& key, int* value, int lo, int hi);
  void Double(const std::string& key, double* value, double lo, double hi);
  void Bool(const std::string& key, bool* value);
  void String(const std::string& key, std::string* value);
  void UInt64(const std::string& key, uint64_t* value);
  // Keys of the map at `key` (empty when absent), marking the map itself as known.
  std::vector<std::string> MapKeys(const std::string& key);
  void Error(const std::string& key, const std::string& what);
  // "file:line: key 'a.b'" (the line when the key is present).
  std::string Where(const std::string& key);

  // Adds an error for every key present in the file but never read.
  void ReportUnknownKeys();
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  YAML::Node Find(const std::string& key);
  void CollectKeys(const YAML::Node& node, const std::string& prefix);

  std::string file_;
  YAML::Node root_;
  std::set<std::string> used_;
  std::vector<std::string> errors_;
};

}  // namespace toponav::app
