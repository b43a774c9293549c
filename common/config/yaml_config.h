#pragma once
// Reading YAML configuration with errors that say where: every failure is a ConfigError whose
// message names the file, the key path (e.g. objects[2].size) and what was expected.

#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace tts::config {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A node of a YAML document together with the file and key path it came from.
class ConfigNode {
 public:
  // Throws ConfigError if the file cannot be read or is not valid YAML.
  static ConfigNode LoadFile(const std::string& path);
  static ConfigNode Parse(const std::string& text, const std::string& source);
  // A file (empty path: an empty document) with command-line overrides applied on top, each
  // "key.path=value" (the value read as YAML, e.g. 0.1, true, [1, 2]). Missing maps on the
  // path are created. The source in errors names the file and the overrides. Throws
  // ConfigError for an override without '=' or an empty key, or a path through a non-map.
  static ConfigNode LoadWithOverrides(const std::string& path, const std::vector<std::string>& overrides);

  bool Has(const std::string& key) const;
  ConfigNode operator[](const std::string& key) const;  // must exist
  ConfigNode operator[](size_t index) const;            // must exist
  size_t size() const;                                  // of a sequence (0 if absent)
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsMap() const { return node_.IsMap(); }
  bool IsNull() const { return !node_.IsDefined() || node_.IsNull(); }
  std::vector<std::string> Keys() const;  // of a map, in file order

  double AsDouble() const;  // finite: NaN and infinities are refused
  int AsInt() const;
  bool AsBool() const;
  std::string AsString() const;
  // A sequence of exactly N numbers.
  template <int N>
  Eigen::Matrix<double, N, 1> AsVector() const {
    const std::vector<double> v = AsDoubles(N);
    return Eigen::Map<const Eigen::Matrix<double, N, 1>>(v.data());
  }
  std::vector<double> AsDoubles(int expected_size = -1) const;

  // Value of an optional key, or the fallback when absent.
  double Get(const std::string& key, double fallback) const;
  int Get(const std::string& key, int fallback) const;
  bool Get(const std::string& key, bool fallback) const;
  std::string Get(const std::string& key, const std::string& fallback) const;

  // Refuses keys that are not in `allowed` (catches typos instead of silently ignoring them).
  void RequireOnlyKeys(const std::vector<std::string>& allowed) const;

  [[noreturn]] void Fail(const std::string& expected) const;
  const std::string& path() const { return path_; }
  const std::string& source() const { return source_; }

 private:
  ConfigNode(YAML::Node node, std::string source, std::string path)
      : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}
  std::string Describe() const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
};

}  // namespace tts::config
