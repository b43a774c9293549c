#pragma once
// The relation predictor as the planner uses it, whatever its Table II mode: one check takes
// the perceived instances of both views and the gripper's opening, and gives the relation of
// every perceived ordered pair (debounced by the windowed argmax; in cascade mode confirmed by
// the verifier), the changes accepted at this check, and what the check cost. The planner
// reads nothing else about relations. Modes: only_ltp (MakeLtpMonitor, here); only_verifier
// and cascade are built on the verifier (relation/verifier*.h).

#include <memory>
#include <string>
#include <vector>

#include "controllers/tts/perception/instance_view.h"
#include "controllers/tts/relation/change_flag.h"
#include "controllers/tts/relation/ltp_model.h"
#include "controllers/tts/relation/verifier.h"
#include "robots/camera_frame.h"

namespace tts::relation {

struct PairRelation {
  std::string subject, object;
  int code = -1;  // relation code (common/relations/vocabulary.h)
};

struct RelationCheck {
  // Every perceived ordered pair that has a feasible relation, with its current relation.
  std::vector<PairRelation> table;
  std::vector<Flag> changes;        // accepted at this check (in cascade mode: confirmed)
  std::vector<std::string> events;  // for the trace: "flag (a, apart -> on, b)", verifier calls
  int verifier_calls = 0;
  double modelled_compute_s = 0;  // sim time the robot holds for this check (verifier latency)
  double measured_compute_s = 0;  // wall time the check really took
  // The pair's relation in `table`, -1 if the pair was not perceived.
  int CodeOf(const std::string& subject, const std::string& object) const;
};

class RelationMonitor {
 public:
  virtual ~RelationMonitor() = default;
  virtual std::string mode() const = 0;  // "only_ltp", "only_verifier", "cascade"
  virtual void Reset() = 0;              // a new episode: forgets every pair's relation
  // `views` and `instances` as BuildLtpInput takes them (kNumViews each).
  virtual RelationCheck Check(const std::vector<robots::CameraFrame>& views,
                              const std::vector<std::vector<perception::InstanceView>>& instances,
                              double gripper_width_m) = 0;
};

// only_ltp: the LTP's feasible argmax of every pair through a ChangeFlagger of `flag_window`.
std::unique_ptr<RelationMonitor> MakeLtpMonitor(std::shared_ptr<LtpPredictor> ltp, int flag_window);

// only_verifier: every perceived pair with a feasible relation goes to the verifier at every
// check (one call each); its answer is the pair's relation, a change accepted as soon as the
// answer differs (the paper's "Only VLM"). A pair without an answer keeps its relation.
std::unique_ptr<RelationMonitor> MakeVerifierMonitor(std::shared_ptr<RelationVerifier> verifier);

// cascade: the LTP's windowed-argmax flags (window `flag_window`); each flag is one verifier
// call on its pair, which confirms it (the answer is the flag's new relation: the change is
// accepted) or rejects it (any other answer, or none: the pair keeps its old relation).
std::unique_ptr<RelationMonitor> MakeCascadeMonitor(std::shared_ptr<LtpPredictor> ltp,
                                                    std::shared_ptr<RelationVerifier> verifier, int flag_window);

struct CascadeOptions {
  int flag_window = 1;
  // When the verifier answers a third relation (neither the flag's old nor its new one), take
  // its answer as the change instead of rejecting the flag. Off: the paper's confirm-or-reject.
  bool verifier_corrects = false;
  // > 0: also ask the verifier about a pair whose LTP probability of its current relation (softmax
  // over the feasible ones) fell below this, though the argmax did not flip; an answer other than
  // the current relation becomes the change. 0: only flags call the verifier (the paper's rule).
  double doubt_probability = 0;
  // > 0: after the verifier rejects a flag, the same change of that pair (same new relation) is
  // not asked about again for this many checks — the LTP keeps raising a change it misreads at
  // every check, and each call holds the robot. 0: ask every time (the paper's rule).
  int reject_backoff_checks = 0;
};
std::unique_ptr<RelationMonitor> MakeCascadeMonitor(std::shared_ptr<LtpPredictor> ltp,
                                                    std::shared_ptr<RelationVerifier> verifier,
                                                    const CascadeOptions& options);

// "flag (a, apart -> on, b)" — how a change reads in events.
std::string DescribeChange(const Flag& flag);

}  // namespace tts::relation
