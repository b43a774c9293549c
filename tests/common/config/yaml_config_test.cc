// The strict YAML reader: what yaml-cpp accepts but a config never means is refused, naming the
// file and the line or key; values are echoed on one short line.

#include "common/config/yaml_config.h"

#include <gtest/gtest.h>

namespace tts::config {
namespace {

std::string Refusal(const std::string& yaml) {
  try {
    const ConfigNode root = ConfigNode::Parse(yaml, "bad.yaml");
    root["a"].AsDouble();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlConfig, ADuplicateKeyIsRefusedWithItsLine) {
  EXPECT_EQ(Refusal("a: 1\nb: 2\n"), "");
  EXPECT_EQ(Refusal("a: 1\nb: 2\na: 3\n"), "bad.yaml: line 3: key 'a' is given twice");
  EXPECT_EQ(Refusal("a: 1\nlist:\n  - {x: 1, y: 2, x: 3}\n"), "bad.yaml: line 3: key 'list[0].x' is given twice");
}

TEST(YamlConfig, AComplexKeyIsRefused) {
  EXPECT_NE(Refusal("a: 1\n? [p, q]\n: 1\n").find("bad.yaml: line 2: a key must be a plain name"), std::string::npos);
}

TEST(YamlConfig, NonFiniteNumbersAreRefused) {
  EXPECT_NE(Refusal("a: .nan\n").find("key 'a': expected a finite number"), std::string::npos);
  EXPECT_NE(Refusal("a: -.inf\n").find("expected a finite number"), std::string::npos);
}

TEST(YamlConfig, AValueIsEchoedOnOneShortLine) {
  const std::string message = Refusal("a: \"two\\nlines\"\n");
  EXPECT_NE(message.find("got 'two\\nlines'"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  const std::string long_value = Refusal("a: " + std::string(500, 'x') + "\n");
  EXPECT_NE(long_value.find("..."), std::string::npos);
  EXPECT_LT(long_value.size(), 150u);
}

TEST(YamlConfig, InvalidUtf8InTextIsRefused) {
  EXPECT_EQ(Refusal("a: 1\nb: \"\xFF\"\n"), "bad.yaml: line 2 is not valid UTF-8 (config files must be UTF-8)");
}

}  // namespace
}  // namespace tts::config
