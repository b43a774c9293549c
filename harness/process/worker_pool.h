#pragma once
// Runs jobs in forked worker processes, at most `jobs` at a time (evaluation sweeps and data
// collection: one episode per worker, so a crash or a leak ends with its episode). A worker
// dies with the parent (PR_SET_PDEATHSIG): killing a long run leaves no orphans writing behind
// it. Workers report through files they write; the pool only says how each ended.

#include <sys/types.h>

#include <functional>
#include <map>
#include <string>

namespace tts::process {

struct WorkerExit {
  int job = 0;
  bool exited_zero = false;  // returned 0 from its work
  std::string why;           // otherwise: "exited with code 3", "killed by signal 9"
};

class WorkerPool {
 public:
  explicit WorkerPool(int jobs);  // jobs < 1 counts as 1
  ~WorkerPool();                  // kills and reaps workers still running
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  bool full() const { return static_cast<int>(running_.size()) >= jobs_; }
  int running() const { return static_cast<int>(running_.size()); }

  // Forks a worker that runs work() and exits with its return value (an exception escaping
  // work() exits with 3 after printing it). Returns at once. Throws std::runtime_error if fork
  // fails.
  void Start(int job, const std::function<int()>& work);
  // Blocks until one worker ends. Throws std::logic_error if none is running.
  WorkerExit WaitOne();
  // Kills every running worker and reaps it.
  void KillAll();

 private:
  int jobs_;
  pid_t parent_;
  std::map<pid_t, int> running_;  // pid -> job
};

}  // namespace tts::process
