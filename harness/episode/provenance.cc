#include "harness/episode/provenance.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <fstream>

#include "common/config/data_path.h"

namespace tts::episode {
namespace {

std::string CommandOutput(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 256> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string CpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

metrics::Provenance CurrentProvenance() {
  // Computed once per process: the commit and machine do not change within a run.
  static const metrics::Provenance fixed = [] {
    metrics::Provenance p;
    p.commit = CommandOutput("git -C '" + config::DataRoot() + "' describe --always --dirty --abbrev=12 2>/dev/null");
    if (p.commit.empty()) p.commit = "unknown";
    std::array<char, 256> host{};
    gethostname(host.data(), host.size() - 1);
    p.host = host.data();
    p.cpu = CpuModel();
    p.tts_version = TTS_VERSION;
    return p;
  }();
  metrics::Provenance p = fixed;
  const std::time_t now = std::time(nullptr);
  std::array<char, 32> stamp{};
  std::strftime(stamp.data(), stamp.size(), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  p.start_time_utc = stamp.data();
  return p;
}

}  // namespace tts::episode
