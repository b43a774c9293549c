#pragma once
// One sweep at a time per results folder, controller and shard: `tts eval` into a folder another
// `tts eval` is still writing (the same controller and shard) is refused instead of both
// running the same episodes. An advisory flock(2) on a file in the folder, released when the
// process ends, however it ends (kill -9 included), so a killed run never leaves a stale lock.
// Shards of one sweep (--shard i/N) lock apart and may run at the same time.

#include <stdexcept>
#include <string>

namespace tts::eval {

class OutputBusyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputLock {
 public:
  // Creates out_dir if needed. Throws OutputBusyError naming the folder (and the holder's pid)
  // if another process holds the lock, std::runtime_error if the lock file cannot be made.
  OutputLock(const std::string& out_dir, const std::string& controller, int shard_index, int shard_count);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace tts::eval
