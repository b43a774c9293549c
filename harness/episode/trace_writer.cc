#include "harness/episode/trace_writer.h"

#include <cmath>
#include <stdexcept>

namespace tts::episode {

TraceWriter::TraceWriter(const std::string& path) {
  if (path.empty()) return;
  out_.open(path, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error(path + ": cannot write the trace");
}

void TraceWriter::Write(double t_s, const std::string& type, nlohmann::ordered_json fields) {
  if (!out_.is_open()) return;
  nlohmann::ordered_json line;
  line["t"] = std::round(t_s * 1e6) / 1e6;  // µs: enough, and stable text across runs
  line["type"] = type;
  for (auto& [key, value] : fields.items()) line[key] = value;
  // Invalid UTF-8 (bytes from a file or a controller) becomes U+FFFD rather than a throw that
  // would cut the trace short.
  out_ << line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  out_.flush();
}

}  // namespace tts::episode
