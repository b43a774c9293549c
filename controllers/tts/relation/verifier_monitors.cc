// The verifier's modes of RelationMonitor (relation_monitor.h): only_verifier and cascade.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "common/relations/vocabulary.h"
#include "controllers/tts/relation/relation_monitor.h"

namespace tts::relation {

namespace {

using Clock = std::chrono::steady_clock;

std::string NameOf(int code) { return code < 0 ? std::string("none") : relations::Name(code); }

// Tokens only for geometry, kinds and feasibility (the verifier has its own crops).
LtpInput TokensFor(const std::vector<robots::CameraFrame>& views,
                   const std::vector<std::vector<perception::InstanceView>>& instances, double gripper_width_m) {
  LtpFeatureConfig f;
  f.crop_px = 8;
  return BuildLtpInput(views, instances, gripper_width_m, f);
}

// Softmax probability of relation `code` over the feasible entries of one pair's logits.
double FeasibleProbability(const float* logits, const unsigned char* feasible, int R, int code) {
  double mx = -1e30;
  for (int r = 0; r < R; ++r) {
    if (feasible[r]) mx = std::max(mx, static_cast<double>(logits[r]));
  }
  double sum = 0, p = 0;
  for (int r = 0; r < R; ++r) {
    if (!feasible[r]) continue;
    const double e = std::exp(logits[r] - mx);
    sum += e;
    if (r == code) p = e;
  }
  return sum > 0 ? p / sum : 0.0;
}

bool AnyFeasible(const LtpInput& in, int i, int j) {
  const size_t R = relations::Vocabulary().size();
  const size_t off = (static_cast<size_t>(i) * in.size() + j) * R;
  for (size_t r = 0; r < R; ++r) {
    if (in.feasible[off + r]) return true;
  }
  return false;
}

class VerifierMonitor final : public RelationMonitor {
 public:
  explicit VerifierMonitor(std::shared_ptr<RelationVerifier> v) : verifier_(std::move(v)), flagger_(1) {
    if (!verifier_) throw std::invalid_argument("relation monitor: no verifier given");
  }
  std::string mode() const override { return "only_verifier"; }
  void Reset() override { flagger_.Reset(); }

  RelationCheck Check(const std::vector<robots::CameraFrame>& views,
                      const std::vector<std::vector<perception::InstanceView>>& instances,
                      double gripper_width_m) override {
    const auto start = Clock::now();
    const LtpInput tokens = TokensFor(views, instances, gripper_width_m);
    std::vector<VerifierInput> pairs;
    for (int i = 0; i < tokens.size(); ++i) {
      for (int j = 0; j < tokens.size(); ++j) {
        if (i != j && AnyFeasible(tokens, i, j)) {
          pairs.push_back(BuildVerifierInput(tokens, i, j, views, instances, verifier_->features()));
        }
      }
    }
    const auto answers = verifier_->Verify(pairs);
    RelationCheck check;
    check.verifier_calls = static_cast<int>(pairs.size());
    check.modelled_compute_s = check.verifier_calls * verifier_->modelled_call_s();
    for (size_t k = 0; k < pairs.size(); ++k) {
      const auto& p = pairs[k];
      if (answers[k].code >= 0) {
        if (auto flag = flagger_.Observe(p.subject, p.object, answers[k].code)) {
          check.events.push_back("verifier " + DescribeChange(*flag) + ": accepted");
          check.changes.push_back(*flag);
        }
      } else {
        check.events.push_back("verifier (" + p.subject + ", " + p.object + "): no answer (" + answers[k].note + ")");
      }
      check.table.push_back({p.subject, p.object, flagger_.Current(p.subject, p.object)});
    }
    check.measured_compute_s = std::chrono::duration<double>(Clock::now() - start).count();
    return check;
  }

 private:
  std::shared_ptr<RelationVerifier> verifier_;
  ChangeFlagger flagger_;  // window 1: the current relation is the last answer
};

class CascadeMonitor final : public RelationMonitor {
 public:
  CascadeMonitor(std::shared_ptr<LtpPredictor> ltp, std::shared_ptr<RelationVerifier> v, const CascadeOptions& o)
      : ltp_(std::move(ltp)), verifier_(std::move(v)), options_(o), flagger_(o.flag_window) {
    if (!ltp_) throw std::invalid_argument("relation monitor: no LTP model given");
    if (!verifier_) throw std::invalid_argument("relation monitor: no verifier given");
  }
  std::string mode() const override { return "cascade"; }
  void Reset() override {
    flagger_.Reset();
    rejected_.clear();
    checks_ = 0;
  }

  RelationCheck Check(const std::vector<robots::CameraFrame>& views,
                      const std::vector<std::vector<perception::InstanceView>>& instances,
                      double gripper_width_m) override {
    const auto start = Clock::now();
    ++checks_;
    const int R = static_cast<int>(relations::Vocabulary().size());
    const LtpInput input = BuildLtpInput(views, instances, gripper_width_m, ltp_->config().features);
    const std::vector<float> logits = ltp_->Logits(input);
    const int n = input.size();
    RelationCheck check;
    std::vector<Flag> flags;
    std::vector<VerifierInput> asks;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const size_t off = (static_cast<size_t>(i) * n + j) * R;
        const int arg = FeasibleArgmax(&logits[off], &input.feasible[off], R);
        if (arg < 0) continue;
        const bool seen = flagger_.Current(input.labels[i], input.labels[j]) >= 0;  // not a first sight
        if (auto flag = flagger_.Observe(input.labels[i], input.labels[j], arg)) {
          if (BackingOff(*flag)) {  // rejected lately: keep the old relation, no call
            flagger_.Set(flag->subject, flag->object, flag->from);
            continue;
          }
          check.events.push_back(DescribeChange(*flag));
          flags.push_back(*flag);
          asks.push_back(BuildVerifierInput(input, i, j, views, instances, verifier_->features()));
        } else if (seen && options_.doubt_probability > 0) {
          const int cur = flagger_.Current(input.labels[i], input.labels[j]);
          if (cur >= 0 &&
              FeasibleProbability(&logits[off], &input.feasible[off], R, cur) < options_.doubt_probability) {
            // A doubt: a flag from the current relation to itself, which only a verifier answer
            // of another relation turns into a change (verifier_corrects' rule).
            flags.push_back({input.labels[i], input.labels[j], cur, cur});
            asks.push_back(BuildVerifierInput(input, i, j, views, instances, verifier_->features()));
            check.events.push_back("doubt (" + input.labels[i] + ", " + NameOf(cur) + ", " + input.labels[j] + ")");
          }
        }
      }
    }
    const auto answers = verifier_->Verify(asks);
    check.verifier_calls = static_cast<int>(asks.size());
    check.modelled_compute_s = check.verifier_calls * verifier_->modelled_call_s();
    for (size_t k = 0; k < flags.size(); ++k) {
      const Flag& f = flags[k];
      if (f.from == f.to) {  // a doubt
        if (answers[k].code >= 0 && answers[k].code != f.from) {
          Flag changed = f;
          changed.to = answers[k].code;
          flagger_.Set(f.subject, f.object, changed.to);
          check.events.push_back("verifier resolves doubt: " + DescribeChange(changed));
          check.changes.push_back(changed);
        }
      } else if (answers[k].code == f.to) {
        check.events.push_back("verifier confirms " + DescribeChange(f));
        check.changes.push_back(f);
      } else if (options_.verifier_corrects && answers[k].code >= 0 && answers[k].code != f.from) {
        Flag corrected = f;
        corrected.to = answers[k].code;
        flagger_.Set(f.subject, f.object, corrected.to);
        check.events.push_back("verifier corrects " + DescribeChange(f) + " to " + NameOf(corrected.to));
        check.changes.push_back(corrected);
      } else {
        // Rejected: the pair keeps its old relation (and its window starts afresh).
        flagger_.Set(f.subject, f.object, f.from);
        if (options_.reject_backoff_checks > 0)
          rejected_[{f.subject, f.object}] = {f.to, checks_ + options_.reject_backoff_checks};
        check.events.push_back("verifier rejects " + DescribeChange(f) + ": answer " + NameOf(answers[k].code) +
                               (answers[k].note.empty() ? "" : " (" + answers[k].note + ")"));
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        const int cur = flagger_.Current(input.labels[i], input.labels[j]);
        if (cur >= 0) check.table.push_back({input.labels[i], input.labels[j], cur});
      }
    }
    check.measured_compute_s = std::chrono::duration<double>(Clock::now() - start).count();
    return check;
  }

 private:
  std::shared_ptr<LtpPredictor> ltp_;
  std::shared_ptr<RelationVerifier> verifier_;
  CascadeOptions options_;
  ChangeFlagger flagger_;
  // Whether `flag` repeats a change the verifier rejected less than reject_backoff_checks ago.
  bool BackingOff(const Flag& flag) const {
    const auto it = rejected_.find({flag.subject, flag.object});
    return it != rejected_.end() && it->second.first == flag.to && checks_ <= it->second.second;
  }
  // Per pair: the rejected new relation and the last check it is not asked about again.
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> rejected_;
  int checks_ = 0;
};

}  // namespace

std::unique_ptr<RelationMonitor> MakeVerifierMonitor(std::shared_ptr<RelationVerifier> verifier) {
  return std::make_unique<VerifierMonitor>(std::move(verifier));
}

std::unique_ptr<RelationMonitor> MakeCascadeMonitor(std::shared_ptr<LtpPredictor> ltp,
                                                    std::shared_ptr<RelationVerifier> verifier, int flag_window) {
  CascadeOptions o;
  o.flag_window = flag_window;
  return MakeCascadeMonitor(std::move(ltp), std::move(verifier), o);
}

std::unique_ptr<RelationMonitor> MakeCascadeMonitor(std::shared_ptr<LtpPredictor> ltp,
                                                    std::shared_ptr<RelationVerifier> verifier,
                                                    const CascadeOptions& options) {
  return std::make_unique<CascadeMonitor>(std::move(ltp), std::move(verifier), options);
}

}  // namespace tts::relation
