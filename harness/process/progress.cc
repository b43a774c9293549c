#include "harness/process/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace tts::process {

Progress::Progress(int total) : total_(total), tty_(isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

void Progress::Done(const std::string& label, const std::string& what) {
  ++done_;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ > 0 ? elapsed / done_ * std::max(0, total_ - done_) : 0;
  if (tty_) {
    const int width = 30, filled = total_ > 0 ? std::min(width, width * done_ / total_) : width;
    std::fprintf(stderr, "\r[%s%s] %d/%d  %-24s %-12s eta %4.0f s ", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done_, total_, label.c_str(), what.c_str(), eta);
    if (done_ >= total_) std::fprintf(stderr, "\n");
  } else {
    std::fprintf(stderr, "[%d/%d] %s: %s (eta %.0f s)\n", done_, total_, label.c_str(), what.c_str(), eta);
  }
}

}  // namespace tts::process
