// One run per output folder: an advisory lock (flock(2)) on a lock file, held for the whole run.
// A second run into a locked folder is refused (InputError naming the option, the folder and the
// holder's pid and command: exit code 2). The kernel drops the lock with the holder's file
// descriptor, so a killed run leaves no stale lock (its lock file may stay behind; the next run
// takes it over). On a file system without flock the lock is not held, and warning() says so.
//
//   OutputFolderLock lock = OutputFolderLock::inFolder("out/run1", "-o");  //
//   out/run1/.graintwin.lock
//   ... write into out/run1 ...
//   // released when `lock` goes out of scope (the lock file is removed)
#pragma once

#include <sys/types.h>
#include <string>

namespace graintwin {

inline constexpr const char* kOutputLockFile = ".graintwin.lock";

class OutputFolderLock {
 public:
  // Locks FOLDER/.graintwin.lock, creating FOLDER (and its parents) when missing. A folder it
  // created is removed again on release when nothing but the lock file was put into it.
  static OutputFolderLock inFolder(const std::string& folder, const std::string& option);
  // Locks PARENT/.NAME.graintwin.lock for a target PARENT/NAME that is replaced as a whole
  // (written elsewhere, then renamed into place), creating PARENT when missing.
  static OutputFolderLock beside(const std::string& target, const std::string& option);

  OutputFolderLock(OutputFolderLock&& other) noexcept;
  OutputFolderLock& operator=(OutputFolderLock&&) = delete;
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;
  ~OutputFolderLock();  // releases: removes the lock file, then closes it

  // True when the lock is held (false: the file system does not support flock).
  bool held() const { return fd_ >= 0; }
  // Why the lock is not held ("" when it is).
  const std::string& warning() const { return warning_; }
  const std::string& path() const { return path_; }

  // The pid in a lock file (its first line, "pid N"); 0 when unreadable or empty.
  static pid_t holderPid(const std::string& lock_path);

 private:
  OutputFolderLock(std::string lock_path, std::string folder, bool created_folder);
  void acquire(const std::string& shown_folder, const std::string& option);

  std::string path_;     // the lock file
  std::string folder_;   // removed on release when created here and left empty; "" else
  int fd_ = -1;          // the open, locked lock file; -1: not held
  std::string warning_;  // why not held
};

}  // namespace graintwin
