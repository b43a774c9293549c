#include "harness/eval/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace tts::eval {

OutputLock::OutputLock(const std::string& out_dir, const std::string& controller, int shard_index, int shard_count) {
  std::filesystem::create_directories(out_dir);
  path_ = (std::filesystem::path(out_dir) / (".lock-" + controller + "-shard-" + std::to_string(shard_index) + "-of-" +
                                             std::to_string(shard_count)))
              .string();
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path_ + ": cannot create the lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder;
    std::ifstream(path_) >> holder;
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw std::runtime_error(path_ + ": cannot lock: " + std::strerror(err));
    throw OutputBusyError(out_dir + " is being written by another tts eval of " + controller +
                          (shard_count > 1 ? " shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count)
                                           : std::string()) +
                          (holder.empty() ? std::string() : " (pid " + holder + ")") +
                          ": wait for it to finish (rerun then to resume), or write to another --out");
  }
  // The holder's pid, for the message above; the lock itself is the flock, not the contents.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::write(fd_, pid.data(), pid.size()) < 0) {
    // The pid is only for the message: a failed write leaves the lock held all the same.
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace tts::eval
