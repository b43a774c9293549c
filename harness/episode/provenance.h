#pragma once
// Where a result came from: the harness's commit, the machine, the time.

#include "metrics/result_record.h"

namespace tts::episode {

// Commit from `git -C <source dir> describe --always --dirty` (or "unknown"), host name, CPU
// model from /proc/cpuinfo, the current UTC time, and the project version.
metrics::Provenance CurrentProvenance();

}  // namespace tts::episode
