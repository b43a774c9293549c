#pragma once
// The hash the project keys configs and results by: 64-bit FNV-1a-style over the bytes, as hex.
// Not cryptographic; it tells two texts apart. (Its offset basis, 1469598103934665603, is one
// digit short of FNV's published one; kept, because stored records' config_hash used it.)

#include <cstdint>
#include <sstream>
#include <string>

namespace tts::config {

inline std::string TextHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream s;
  s << std::hex << h;
  return s.str();
}

}  // namespace tts::config
