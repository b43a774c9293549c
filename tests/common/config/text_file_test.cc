// Text files are read under one rule: regular files only, a size ceiling, valid UTF-8; each
// refusal names the file.

#include "common/config/text_file.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "common/config/yaml_config.h"

namespace tts::config {
namespace {

std::string Refusal(const std::string& path, size_t max_bytes = kMaxTextFileBytes) {
  try {
    ReadTextFile(path, max_bytes);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

class TextFileTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_ = std::filesystem::temp_directory_path() / ("tts_text_file_" + std::to_string(getpid()));
};

TEST_F(TextFileTest, ReadsAValidFileWhole) {
  const std::string text = "name: caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x90\xB8\nnext: line\n";
  EXPECT_EQ(ReadTextFile(Write("ok.yaml", text)), text);
}

TEST_F(TextFileTest, RefusesWhatIsNotARegularFile) {
  EXPECT_NE(Refusal("/dev/zero").find("/dev/zero: not a regular file"), std::string::npos);
  EXPECT_NE(Refusal(dir_.string()).find("not a regular file"), std::string::npos);
  EXPECT_NE(Refusal((dir_ / "missing.yaml").string()).find("missing.yaml: cannot open"), std::string::npos);
}

TEST_F(TextFileTest, RefusesAFileOverTheLimit) {
  const std::string path = Write("big.yaml", std::string(101, 'a'));
  EXPECT_EQ(ReadTextFile(path, 101).size(), 101u);
  EXPECT_NE(Refusal(path, 100).find("big.yaml: larger than 100 bytes"), std::string::npos);
}

TEST_F(TextFileTest, RefusesInvalidUtf8NamingTheLine) {
  EXPECT_NE(Refusal(Write("ff.yaml", "a: 1\ninstruction: \xFF\n")).find("ff.yaml: line 2 is not valid UTF-8"),
            std::string::npos);
  // A UTF-16 file starts with the byte-order mark FF FE, which is no UTF-8.
  EXPECT_NE(Refusal(Write("utf16.yaml", std::string("\xFF\xFE"
                                                    "a\0:\0",
                                                    6)))
                .find("line 1"),
            std::string::npos);
}

TEST(Utf8, RejectsOverlongSurrogateAndTruncatedSequences) {
  EXPECT_EQ(FirstInvalidUtf8Line("plain\nascii"), 0u);
  EXPECT_EQ(FirstInvalidUtf8Line("\xC0\xAF"), 1u);          // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8Line("ok\n\xED\xA0\x80"), 2u);  // a UTF-16 surrogate
  EXPECT_EQ(FirstInvalidUtf8Line("\xF4\x90\x80\x80"), 1u);  // past U+10FFFF
  EXPECT_EQ(FirstInvalidUtf8Line("a\nb\n\xE2\x82"), 3u);    // cut short at the end
  EXPECT_EQ(FirstInvalidUtf8Line("\xE2\x82\xAC\xF0\x9F\x90\xB8"), 0u);
}

TEST(OneLineExcerpt, CutsAtACharacterAndShowsOnlyValidUtf8OnOneLine) {
  EXPECT_EQ(OneLineExcerpt("short", 60), "short");
  EXPECT_EQ(OneLineExcerpt("a\nb\tc", 60), "a\\nb?c");
  EXPECT_EQ(OneLineExcerpt("abcdef", 3), "abc...");
  // The euro sign (3 bytes) is not split: the cut comes before the next character.
  EXPECT_EQ(OneLineExcerpt("ab\xE2\x82\xAC" "cd", 3), "ab\xE2\x82\xAC...");
  EXPECT_EQ(OneLineExcerpt("caf\xE9 \xFF\xE2\x82", 60), "caf? ???");
  const std::string bytes = [] {
    std::string b;
    for (int i = 0; i < 256; ++i) b += static_cast<char>(i);
    return b + b;
  }();
  for (size_t max = 0; max < bytes.size(); max += 7) EXPECT_EQ(FirstInvalidUtf8Line(OneLineExcerpt(bytes, max)), 0u);
}

}  // namespace
}  // namespace tts::config
