#pragma once
// An exclusive lock on a run directory for as long as a run writes into it, so that two
// sphlab processes (two studies sharing an output directory, or a study and a hand-started
// `sphlab run --resume`) never write one run's files at once. flock(2) on DIR/.sphlab.lock:
// the kernel drops the lock when the process ends, however it ends (no stale locks after a
// crash or SIGKILL). The file holds the owner's pid, for the message.
#include <filesystem>

namespace sph {

class DirectoryLock {
 public:
  /// Locks `directory` (which must exist). Throws sph::RuntimeError naming the directory and
  /// the pid holding it if another process (or another DirectoryLock) has it.
  explicit DirectoryLock(const std::filesystem::path& directory);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  static constexpr const char* file_name = ".sphlab.lock";

 private:
  int fd_ = -1;
};

}  // namespace sph
