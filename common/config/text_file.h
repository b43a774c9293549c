#pragma once
// Reading a whole text file that a person wrote (YAML, URDF, a record): one rule for every
// file the project reads as text. It must be a regular file (not a device or a FIFO, which
// could be endless), at most `max_bytes` long, and valid UTF-8; otherwise a ConfigError names
// the file and what was wrong. Nothing is read past the limit.

#include <cstddef>
#include <string>

namespace tts::config {

// The default ceiling: far above any config the project ships (the largest is ~40 kB).
inline constexpr std::size_t kMaxTextFileBytes = 4 << 20;

std::string ReadTextFile(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes);

// The 1-based line of the first byte that is not UTF-8, or 0 if all of `text` is valid.
std::size_t FirstInvalidUtf8Line(const std::string& text);

// `text` as one short line for a message: cut at a character once `max_bytes` are shown (then
// "..."), a newline shown as \n, other control bytes and bytes that are not UTF-8 as '?'. Always
// valid UTF-8, so that it can go into a JSON record (a trace, a result) whatever `text` held.
std::string OneLineExcerpt(const std::string& text, std::size_t max_bytes);

}  // namespace tts::config
