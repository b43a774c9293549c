#include "harness/cli/cli_validators.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace tts::cli {

CLI::Validator FiniteRange(double min, double max) {
  std::ostringstream range;
  range << "[" << min << " - " << max << "]";
  return CLI::Validator(
      [min, max, range = range.str()](std::string& text) -> std::string {
        double value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
          return "expected a finite number in " + range + ", got '" + text + "'";
        }
        if (value < min || value > max) return "value " + text + " not in range " + range;
        return "";
      },
      "FLOAT in " + range.str());
}

CLI::Validator SeedNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (text.empty() || ec != std::errc() || ptr != end) {
          return "expected a seed: a whole number from 0 to 18446744073709551615, got '" + text + "'";
        }
        return "";
      },
      "UINT64");
}

CLI::Validator NotAFlag() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.rfind("--", 0) == 0) return "expected a value, got the flag '" + text + "' (is a value missing?)";
        return "";
      },
      "");
}

}  // namespace tts::cli
