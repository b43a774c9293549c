#pragma once
// Relation-predictor metrics of Table II: relation accuracy over checked pairs, and change
// detection (recall, precision, delay) from a predictor's flags against the true changes.
//
// Matching: a true change of pair (x, y) to relation r at time t is detected by the first
// not yet matched flag of the same pair to the same r raised in [t - early_s, t + late_s];
// recall = detected changes / true changes, precision = matched flags / flags, delay = flag
// time - change time of the matched ones.

#include <string>
#include <vector>

namespace tts::metrics {

struct RelationEvent {  // a true change or a flag
  std::string subject, object;
  int to = -1;     // relation code
  double t_s = 0;  // time in the demo
};

struct ChangeMatch {
  int true_changes = 0;
  int detected = 0;  // true changes matched by a flag
  int flags = 0;
  int matched_flags = 0;
  std::vector<double> delays_s;       // of the detected changes
  std::vector<RelationEvent> missed;  // true changes no flag matched
};

// One demo's changes and flags (any order). Throws std::invalid_argument if early_s or late_s < 0.
ChangeMatch MatchChanges(const std::vector<RelationEvent>& truth, const std::vector<RelationEvent>& flags,
                         double early_s, double late_s);
// Sums b into a.
void Accumulate(ChangeMatch* a, const ChangeMatch& b);

}  // namespace tts::metrics
