#pragma once
// One progress line on stderr for a long run of episodes: a bar redrawn in place on a
// terminal, one line per episode otherwise (logs, CI).

#include <chrono>
#include <string>

namespace tts::process {

class Progress {
 public:
  explicit Progress(int total);
  // One more item finished: `label` names it (scenario and seed), `what` says how it went.
  void Done(const std::string& label, const std::string& what);
  // The total changed (e.g. a failed attempt is retried).
  void SetTotal(int total) { total_ = total; }

 private:
  int total_;
  int done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tts::process
