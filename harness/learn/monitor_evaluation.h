#pragma once
// Table II on held-out demos (those without @annotated) for any relation-monitor modes
// (only_ltp, only_verifier, cascade: relation_monitor.h): every `check_every` frames each
// frame is perceived once (the perception stand-in) and handed to every monitor; the
// relation each monitor reports for a recorded pair (what the planner would read) is compared
// with the true relation, and its accepted changes of recorded pairs are matched to the
// dataset's true changes (/transitions) as ltp_evaluation.h does. Verifier calls, the modelled
// verifier time and the measured compute are summed per rollout.

#include <string>
#include <vector>

#include "controllers/tts/relation/relation_monitor.h"
#include "harness/learn/ltp_evaluation.h"
#include "metrics/table2.h"

namespace tts::learn {

// Indices of the transitions whose new relation then holds for at least `min_frames` frames: to
// the same pair's next change (its frame_end), or to `num_samples` (the demo's end).
std::vector<size_t> PersistentTransitions(const std::vector<dataset::Transition>& transitions, int num_samples,
                                          int min_frames);

// One row per (mode, family) found and an "all" row per mode, modes in the order given.
std::vector<metrics::Table2Row> EvaluateMonitors(const std::vector<relation::RelationMonitor*>& monitors,
                                                 const std::vector<std::string>& files, const LtpEvalOptions& options);

}  // namespace tts::learn
