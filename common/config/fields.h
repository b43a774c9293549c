#pragma once
// One description of a config struct's fields, used both to read it strictly from YAML and to
// dump it with every default filled in, so the two never disagree. A struct describes itself
// with a function template over a visitor:
//
//   template <class V> void DescribeFields(Options& o, V& v) {
//     v("speed_mps", o.speed_mps);
//     v.Section("planner", o.planner);  // a nested struct with its own DescribeFields
//   }
//
// ReadFields(node, &options) sets the fields present in `node` (the others keep their
// defaults) and refuses keys that are not fields; DumpFields(options) gives the JSON object
// of every field in description order.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/config/yaml_config.h"

namespace tts::config {

class FieldReader {
 public:
  explicit FieldReader(const ConfigNode& node) : node_(node) {}

  void operator()(const char* key, double& value) {
    Read(key, [&](const ConfigNode& n) { value = n.AsDouble(); });
  }
  void operator()(const char* key, int& value) {
    Read(key, [&](const ConfigNode& n) { value = n.AsInt(); });
  }
  void operator()(const char* key, bool& value) {
    Read(key, [&](const ConfigNode& n) { value = n.AsBool(); });
  }
  void operator()(const char* key, std::string& value) {
    Read(key, [&](const ConfigNode& n) { value = n.AsString(); });
  }
  template <class T>
  void Section(const char* key, T& section) {
    Read(key, [&](const ConfigNode& n) {
      if (!n.IsMap()) n.Fail("a map of settings");
      FieldReader inner(n);
      DescribeFields(section, inner);
      inner.Finish();
    });
  }
  // Refuses the keys of the node that no field claimed.
  void Finish() const { node_.RequireOnlyKeys(known_); }

 private:
  template <class F>
  void Read(const char* key, F&& read) {
    known_.emplace_back(key);
    if (node_.IsMap() && node_.Has(key)) read(node_[key]);
  }

  ConfigNode node_;
  std::vector<std::string> known_;
};

class FieldDumper {
 public:
  template <class T>
  void operator()(const char* key, const T& value) {
    json_[key] = value;
  }
  template <class T>
  void Section(const char* key, T& section) {
    FieldDumper inner;
    DescribeFields(section, inner);
    json_[key] = inner.json();
  }
  const nlohmann::ordered_json& json() const { return json_; }

 private:
  nlohmann::ordered_json json_ = nlohmann::ordered_json::object();
};

// Reads `node` (a map, or empty/null for all defaults) into `options` over its defaults.
// Throws ConfigError naming the source, the key and what was expected.
template <class T>
void ReadFields(const ConfigNode& node, T* options) {
  if (!node.IsMap() && !node.IsNull()) node.Fail("a map of settings");
  FieldReader reader(node);
  DescribeFields(*options, reader);
  reader.Finish();
}

template <class T>
nlohmann::ordered_json DumpFields(T options) {
  FieldDumper dumper;
  DescribeFields(options, dumper);
  return dumper.json();
}

}  // namespace tts::config
