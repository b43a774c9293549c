#pragma once
// The discrete-event clock of an episode. Time is counted in physics steps (integers, so
// 15 Hz control on a 240 Hz world is exactly every 16 steps with no drift); events at the
// same step run in the order they were scheduled. The physics step itself is the base clock:
// the runner steps the world between the steps that have events.

#include <cstdint>
#include <queue>
#include <vector>

namespace tts::episode {

enum class EventKind {
  kControlStep,    // capture the cameras, run the controller, apply its action
  kPerturbation,   // let the scenario check its perturbation triggers
  kApplyAction,    // apply an action whose modelled compute time has passed
  kProgressCheck,  // true relations, success, health, time limit
};

struct Event {
  int64_t step = 0;  // when, in physics steps since the start
  uint64_t order = 0;
  EventKind kind = EventKind::kControlStep;
};

class EventQueue {
 public:
  void Schedule(int64_t step, EventKind kind) { queue_.push({step, next_order_++, kind}); }
  bool empty() const { return queue_.empty(); }
  const Event& next() const { return queue_.top(); }
  Event Pop() {
    Event e = queue_.top();
    queue_.pop();
    return e;
  }

 private:
  struct Later {
    bool operator()(const Event& a, const Event& b) const {
      return a.step != b.step ? a.step > b.step : a.order > b.order;
    }
  };
  std::priority_queue<Event, std::vector<Event>, Later> queue_;
  uint64_t next_order_ = 0;
};

}  // namespace tts::episode
