#pragma once
// `tts collect`: demonstrations of one scenario into one HDF5 dataset (docs/dataset.md).
//
// Robot demos come from the privileged expert on a seen setting; human videos from the same
// planner driving the human hand with human-like variation (controllers/expert/human_style.h)
// on any setting (the *_human settings list every variation). Each attempt is one episode in a
// worker process, which records it, finds its transitions, computes its point tracks and
// writes a one-demo file under FILE.h5.parts/; the parent merges the parts into FILE.h5 in
// attempt order. A failed episode is not stored: it is counted and the next seed is tried.
// So the stored demos are always the first N successful seeds, whatever --jobs is.
//
// Seeds: attempt a runs seed base_seed + kCollectionSeedOffset + a, never an evaluation seed.
// The first `annotated` stored demos are marked annotated.
//
// Resuming: FILE.h5 keeps its attempts count (/data@attempts); rerunning the same command
// continues after the last merged attempt, reusing parts a killed run finished. Rerunning with
// a larger --episodes extends the file; any other difference in the request is refused.

#include <cstdint>
#include <string>

#include "harness/collect/segment_tracks.h"
#include "harness/dataset/dataset_types.h"

namespace tts::collect {

inline constexpr uint64_t kCollectionSeedOffset = 100000;

struct CollectOptions {
  std::string scenario;  // setting name (scenarios/settings/<name>.yaml) or path
  dataset::Embodiment embodiment = dataset::Embodiment::kRobot;
  int episodes = 0;   // demos to store; 0: the paper's 30 robot demos / 50 human videos
  int annotated = 5;  // the first this many are marked annotated
  int jobs = 1;
  std::string out;        // FILE.h5
  int image_width = 128;  // both views
  int image_height = 128;
  int record_every = 1;     // of the 15 Hz control steps
  int min_hold_frames = 3;  // a relation change counts once the new relation held this long
  int max_attempts = 0;     // give up after this many attempts; 0: 2 * episodes + 10
  // > 0: robot demos are run with this much TCP target noise (m), their clean targets recorded
  // (noisy_demonstrator.h, DART).
  double action_noise_m = 0;
  // ExpertOptions::scale_trial_probability (balancing by trial; 0: never).
  double scale_trial_probability = 0;
  TrackOptions tracks;
};

struct CollectSummary {
  int stored_before = 0;   // demos the file already had
  int stored = 0;          // demos in the file now
  int attempts = 0;        // attempts merged in total (stored + failed)
  int failed = 0;          // failed attempts in total
  double sim_time_s = 0;   // of the demos stored by this run
  double wall_time_s = 0;  // of this run
};

// The paper's defaults: 30 robot demonstrations, 50 human videos per task family.
int DefaultEpisodes(dataset::Embodiment embodiment);

// Throws config::ConfigError (bad scenario), std::invalid_argument (a request that cannot be
// collected, e.g. robot demos on an unseen setting; an existing FILE.h5 that is unreadable or
// holds another request) or std::runtime_error (too many failures, a write error) naming what
// is wrong.
CollectSummary RunCollection(const CollectOptions& options);

}  // namespace tts::collect
