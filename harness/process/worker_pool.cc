#include "harness/process/worker_pool.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>

namespace tts::process {

WorkerPool::WorkerPool(int jobs) : jobs_(std::max(1, jobs)), parent_(getpid()) {}

WorkerPool::~WorkerPool() { KillAll(); }

void WorkerPool::Start(int job, const std::function<int()>& work) {
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed: cannot start a worker");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent_) _exit(4);  // the parent died before prctl took effect
    int code = 3;
    try {
      code = work();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "worker %d: %s\n", job, e.what());
    }
    std::fflush(nullptr);
    _exit(code);
  }
  running_[pid] = job;
}

WorkerExit WorkerPool::WaitOne() {
  if (running_.empty()) throw std::logic_error("WorkerPool::WaitOne: no worker is running");
  for (;;) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) throw std::runtime_error("waitpid failed");
    auto it = running_.find(pid);
    if (it == running_.end()) continue;  // not ours
    WorkerExit e;
    e.job = it->second;
    running_.erase(it);
    e.exited_zero = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!e.exited_zero)
      e.why = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                  : "exited with code " + std::to_string(WEXITSTATUS(status));
    return e;
  }
}

void WorkerPool::KillAll() {
  for (const auto& [pid, job] : running_) kill(pid, SIGKILL);
  for (const auto& [pid, job] : running_) waitpid(pid, nullptr, 0);
  running_.clear();
}

}  // namespace tts::process
