#include "common/config/yaml_config.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/config/text_file.h"

namespace tts::config {

ConfigNode ConfigNode::LoadFile(const std::string& path) { return Parse(ReadTextFile(path), path); }

namespace {

// Refuses what yaml-cpp accepts but a config never means: a key that is not a plain scalar
// (`? [a, b]`), and a key given twice in one map (yaml-cpp keeps both and lookups see the first).
void CheckKeys(const YAML::Node& node, const std::string& source, const std::string& path) {
  if (node.IsSequence()) {
    for (size_t i = 0; i < node.size(); ++i) CheckKeys(node[i], source, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string line = std::to_string(kv.first.Mark().line + 1);
    if (!kv.first.IsScalar())
      throw ConfigError(source + ": line " + line + (path.empty() ? "" : " (under '" + path + "')") +
                        ": a key must be a plain name, not a list or a map");
    const std::string key = kv.first.Scalar();
    const std::string child = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second) throw ConfigError(source + ": line " + line + ": key '" + child + "' is given twice");
    CheckKeys(kv.second, source, child);
  }
}

}  // namespace

ConfigNode ConfigNode::Parse(const std::string& text, const std::string& source) {
  if (const size_t line = FirstInvalidUtf8Line(text))
    throw ConfigError(source + ": line " + std::to_string(line) + " is not valid UTF-8 (config files must be UTF-8)");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  CheckKeys(root, source, "");
  return ConfigNode(root, source, "");
}

ConfigNode ConfigNode::LoadWithOverrides(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigNode base = path.empty() ? Parse("{}", "<defaults>") : LoadFile(path);
  if (base.IsNull()) base.node_ = YAML::Node(YAML::NodeType::Map);
  if (overrides.empty()) return base;
  std::string source = base.source_ + " with";
  for (const std::string& o : overrides) source += " --set " + o;
  YAML::Node root = YAML::Clone(base.node_);
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw ConfigError("--set '" + o + "': expected key.path=value");
    const std::string key = o.substr(0, eq);
    std::vector<std::string> parts;
    for (size_t start = 0;;) {
      const size_t dot = key.find('.', start);
      parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (parts.back().empty()) throw ConfigError("--set '" + o + "': empty part in key '" + key + "'");
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ConfigError("--set '" + o + "': the value is not valid YAML: " + e.msg);
    }
    // yaml-cpp nodes are handles: walk down by reassigning a handle, creating maps as needed.
    std::vector<YAML::Node> chain{root};
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node child = chain.back()[parts[i]];
      if (child.IsDefined() && !child.IsNull() && !child.IsMap())
        throw ConfigError("--set '" + o + "': '" + parts[i] + "' is not a map of settings");
      if (!child.IsDefined() || child.IsNull()) {
        chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
        child = chain.back()[parts[i]];
      }
      chain.push_back(child);
    }
    if (!chain.back().IsMap() && !chain.back().IsNull())
      throw ConfigError("--set '" + o + "': the config is not a map of settings");
    chain.back()[parts.back()] = value;
  }
  return ConfigNode(root, source, "");
}

std::string ConfigNode::Describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  // One line, and short: a value is echoed to say what was found, not to reprint it.
  if (node_.IsScalar()) return "'" + OneLineExcerpt(node_.Scalar(), 60) + "'";
  if (node_.IsSequence()) return "a list";
  return "a map";
}

void ConfigNode::Fail(const std::string& expected) const {
  throw ConfigError(source_ + ": key '" + (path_.empty() ? "<root>" : path_) + "': expected " + expected + ", got " +
                    Describe());
}

bool ConfigNode::Has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

ConfigNode ConfigNode::operator[](const std::string& key) const {
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  if (!node_.IsMap()) Fail("a map with key '" + key + "'");
  YAML::Node child = node_[key];
  if (!child.IsDefined()) throw ConfigError(source_ + ": key '" + child_path + "' is missing");
  return ConfigNode(child, source_, child_path);
}

ConfigNode ConfigNode::operator[](size_t index) const {
  if (!node_.IsSequence() || index >= node_.size())
    Fail("a list with at least " + std::to_string(index + 1) + " entries");
  return ConfigNode(node_[index], source_, path_ + "[" + std::to_string(index) + "]");
}

size_t ConfigNode::size() const { return node_.IsSequence() ? node_.size() : 0; }

std::vector<std::string> ConfigNode::Keys() const {
  if (!node_.IsMap()) Fail("a map");
  std::vector<std::string> keys;
  for (const auto& kv : node_) keys.push_back(kv.first.as<std::string>());
  return keys;
}

double ConfigNode::AsDouble() const {
  if (!node_.IsScalar()) Fail("a number");
  double v = 0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    Fail("a number");
  }
  // .nan and .inf are numbers to YAML but never a sensible setting here.
  if (!std::isfinite(v)) Fail("a finite number");
  return v;
}

int ConfigNode::AsInt() const {
  if (!node_.IsScalar()) Fail("a whole number");
  try {
    return node_.as<int>();
  } catch (const YAML::Exception&) {
    Fail("a whole number");
  }
}

bool ConfigNode::AsBool() const {
  if (!node_.IsScalar()) Fail("true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    Fail("true or false");
  }
}

std::string ConfigNode::AsString() const {
  if (!node_.IsScalar()) Fail("a string");
  return node_.Scalar();
}

std::vector<double> ConfigNode::AsDoubles(int expected_size) const {
  const std::string what =
      expected_size < 0 ? "a list of numbers" : "a list of " + std::to_string(expected_size) + " numbers";
  if (!node_.IsSequence() || (expected_size >= 0 && static_cast<int>(node_.size()) != expected_size)) Fail(what);
  std::vector<double> out;
  for (size_t i = 0; i < node_.size(); ++i) out.push_back((*this)[i].AsDouble());
  return out;
}

double ConfigNode::Get(const std::string& key, double fallback) const {
  return Has(key) ? (*this)[key].AsDouble() : fallback;
}
int ConfigNode::Get(const std::string& key, int fallback) const { return Has(key) ? (*this)[key].AsInt() : fallback; }
bool ConfigNode::Get(const std::string& key, bool fallback) const {
  return Has(key) ? (*this)[key].AsBool() : fallback;
}
std::string ConfigNode::Get(const std::string& key, const std::string& fallback) const {
  return Has(key) ? (*this)[key].AsString() : fallback;
}

void ConfigNode::RequireOnlyKeys(const std::vector<std::string>& allowed) const {
  if (!node_.IsDefined() || node_.IsNull()) return;
  for (const std::string& key : Keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw ConfigError(source_ + ": unknown key '" + (path_.empty() ? key : path_ + "." + key) +
                      "' (expected one of: " + list + ")");
  }
}

}  // namespace tts::config
