#pragma once
// Submitting a sweep (sweep_runner.h) to Slurm: an sbatch job array with one task per shard
// that is not finished yet (each runs `tts sweep shard FILE --out DIR --index $SLURM_ARRAY_TASK_ID`)
// and a merge job that depends on the whole array (afterany: it runs even if tasks failed or
// were cancelled, and then lists their episodes as missing). Submitting again resubmits only
// the shards with missing episodes, so a killed or failed array resumes where it stopped.
// The batch scripts and the tasks' logs are under DIR/slurm/.

#include <string>
#include <vector>

#include "harness/eval/sweep_spec.h"

namespace tts::eval {

struct SlurmSubmission {
  std::vector<int> shards;  // submitted as array tasks (empty: all were finished)
  std::string array_job;    // its job id ("" when nothing was submitted)
  std::string merge_job;
};

// `tts_binary` is what the tasks run (normally this program). Throws std::runtime_error with
// sbatch's message if a submission fails.
SlurmSubmission SubmitSweepToSlurm(const SweepSpec& spec, const std::string& out_dir, const std::string& tts_binary);

// Whether a job is still queued or running (squeue knows it).
bool SlurmJobPending(const std::string& job_id);

}  // namespace tts::eval
