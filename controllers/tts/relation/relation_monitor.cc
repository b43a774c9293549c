#include "controllers/tts/relation/relation_monitor.h"

#include <chrono>
#include <stdexcept>

#include "common/relations/vocabulary.h"

namespace tts::relation {

int RelationCheck::CodeOf(const std::string& subject, const std::string& object) const {
  for (const auto& p : table) {
    if (p.subject == subject && p.object == object) return p.code;
  }
  return -1;
}

std::string DescribeChange(const Flag& f) {
  auto name = [](int code) { return code < 0 ? std::string("none") : relations::Name(code); };
  return "flag (" + f.subject + ", " + name(f.from) + " -> " + name(f.to) + ", " + f.object + ")";
}

namespace {

class LtpMonitor final : public RelationMonitor {
 public:
  LtpMonitor(std::shared_ptr<LtpPredictor> ltp, int flag_window) : ltp_(std::move(ltp)), flagger_(flag_window) {
    if (!ltp_) throw std::invalid_argument("relation monitor: no LTP model given");
  }
  std::string mode() const override { return "only_ltp"; }
  void Reset() override { flagger_.Reset(); }

  RelationCheck Check(const std::vector<robots::CameraFrame>& views,
                      const std::vector<std::vector<perception::InstanceView>>& instances,
                      double gripper_width_m) override {
    const auto start = std::chrono::steady_clock::now();
    const int R = static_cast<int>(relations::Vocabulary().size());
    const LtpInput input = BuildLtpInput(views, instances, gripper_width_m, ltp_->config().features);
    const std::vector<float> logits = ltp_->Logits(input);
    RelationCheck check;
    const int n = input.size();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const size_t off = (static_cast<size_t>(i) * n + j) * R;
        const int arg = FeasibleArgmax(&logits[off], &input.feasible[off], R);
        if (arg < 0) continue;  // no relation is feasible for this pair
        const std::string& a = input.labels[i];
        const std::string& b = input.labels[j];
        if (auto flag = flagger_.Observe(a, b, arg)) {
          check.events.push_back(DescribeChange(*flag));
          check.changes.push_back(*flag);
        }
        check.table.push_back({a, b, flagger_.Current(a, b)});
      }
    }
    check.measured_compute_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return check;
  }

 private:
  std::shared_ptr<LtpPredictor> ltp_;
  ChangeFlagger flagger_;
};

}  // namespace

std::unique_ptr<RelationMonitor> MakeLtpMonitor(std::shared_ptr<LtpPredictor> ltp, int flag_window) {
  return std::make_unique<LtpMonitor>(std::move(ltp), flag_window);
}

}  // namespace tts::relation
