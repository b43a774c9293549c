#include "controllers/tts/policy/look_timer.h"

#include <algorithm>

namespace tts::policy {

long LookTimer::HalfSteps() const { return std::max(1L, (look_steps_ + 1) / 2); }

bool LookTimer::Step(bool lost) {
  if (lost) {
    ++missing_;
    found_ = 0;
  } else if (++found_ >= HalfSteps()) {
    missing_ = 0;
  }
  const bool was = looking_;
  looking_ = look_steps_ > 0 && (lost ? looking_ || missing_ >= look_steps_ : looking_ && found_ < HalfSteps());
  started_ = looking_ && !was;
  return looking_;
}

}  // namespace tts::policy
