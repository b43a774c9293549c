#include "common/config/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/config/yaml_config.h"

namespace tts::config {

namespace {

// The length of the UTF-8 sequence starting at text[i], or 0 if it is not a valid one
// (overlong forms, surrogates and code points past U+10FFFF are invalid too).
std::size_t SequenceLength(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace

std::size_t FirstInvalidUtf8Line(const std::string& text) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = SequenceLength(text, i);
    if (n == 0) return line;
    if (text[i] == '\n') ++line;
    i += n;
  }
  return 0;
}

std::string OneLineExcerpt(const std::string& text, std::size_t max_bytes) {
  std::string shown;
  for (std::size_t i = 0; i < text.size();) {
    if (shown.size() >= max_bytes) {
      shown += "...";
      break;
    }
    const std::size_t n = SequenceLength(text, i);
    if (n == 0) {
      shown += '?';
      ++i;
      continue;
    }
    if (text[i] == '\n') {
      shown += "\\n";
    } else if (n == 1 && static_cast<unsigned char>(text[i]) < 0x20) {
      shown += '?';
    } else {
      shown.append(text, i, n);
    }
    i += n;
  }
  return shown;
}

std::string ReadTextFile(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw ConfigError(path + ": cannot open the file (no such file)");
  if (!std::filesystem::is_regular_file(status)) throw ConfigError(path + ": not a regular file");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ConfigError(path + ": cannot open the file: " + std::strerror(errno));
  std::string text(max_bytes + 1, '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (file.bad()) throw ConfigError(path + ": error while reading the file");
  text.resize(static_cast<std::size_t>(file.gcount()));
  if (text.size() > max_bytes)
    throw ConfigError(path + ": larger than " + std::to_string(max_bytes) + " bytes, the limit for a text file");
  if (const std::size_t line = FirstInvalidUtf8Line(text))
    throw ConfigError(path + ": line " + std::to_string(line) + " is not valid UTF-8 (text files must be UTF-8)");
  return text;
}

}  // namespace tts::config
