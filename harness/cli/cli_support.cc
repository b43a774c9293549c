#include "harness/cli/cli_support.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tts::cli {

std::vector<double> ParseNumberList(const std::string& text, int expected, const std::string& flag) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) ++used;
    if (item.empty() || used != item.size() || !std::isfinite(v))
      throw UsageError(flag + ": '" + item + "' is not a number");
    values.push_back(v);
  }
  if (!text.empty() && text.back() == ',') throw UsageError(flag + ": trailing comma");
  if (expected >= 0 && static_cast<int>(values.size()) != expected)
    throw UsageError(flag + ": expected " + std::to_string(expected) + " comma-separated numbers, got " +
                     std::to_string(values.size()));
  return values;
}

void RequireFile(const std::string& path, const std::string& flag) {
  std::ifstream f(path);
  if (!f) throw UsageError(flag + ": cannot read file '" + path + "'");
}

void MakeDirectories(const std::string& path) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) throw std::runtime_error(path + ": cannot create directory: " + error.message());
}

std::string JsonArray(const std::vector<double>& values) {
  std::string out = "[";
  char buffer[32];
  for (size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%.9g", values[i]);
    out += (i ? "," : "") + std::string(buffer);
  }
  return out + "]";
}

}  // namespace tts::cli
