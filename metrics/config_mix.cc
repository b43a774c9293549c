#include "metrics/config_mix.h"

#include <map>
#include <utility>

namespace tts::metrics {

std::vector<std::string> MixedConfigCells(const std::vector<ResultRecord>& records) {
  std::map<std::pair<std::string, std::string>, std::map<std::string, int>> cells;
  for (const ResultRecord& r : records) {
    if (r.outcome == kOutcomeError && r.config_hash == "0") continue;  // a crashed worker's
    ++cells[{r.controller, r.scenario}][r.config_hash];
  }
  std::vector<std::string> mixed;
  for (const auto& [cell, hashes] : cells) {
    if (hashes.size() < 2) continue;
    std::string line = cell.first + " on " + cell.second + ":";
    const char* sep = " ";
    for (const auto& [hash, count] : hashes) {
      line += sep + std::to_string(count) + " episodes of config " + hash;
      sep = ", ";
    }
    mixed.push_back(line);
  }
  return mixed;
}

}  // namespace tts::metrics
