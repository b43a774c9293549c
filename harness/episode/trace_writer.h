#pragma once
// An episode's trace: one JSON object per line, in time order, flushed as it goes so that a
// crash leaves the trace up to the crash. Every line has "t" (sim time, s) and "type".

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace tts::episode {

class TraceWriter {
 public:
  // An empty path writes nothing (the episode still runs).
  explicit TraceWriter(const std::string& path);
  void Write(double t_s, const std::string& type, nlohmann::ordered_json fields = nlohmann::ordered_json::object());
  bool enabled() const { return out_.is_open(); }

 private:
  std::ofstream out_;
};

}  // namespace tts::episode
