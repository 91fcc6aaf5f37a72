// Outputs appear complete or not at all: write to a temporary name beside the target, then
// rename over it (atomic on POSIX within one file system).
#pragma once

#include <string>

namespace graintwin {

class AtomicFile {
 public:
  explicit AtomicFile(std::string target);
  ~AtomicFile();  // removes the temporary file if commit() was not called
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write (a unique name in the target's directory).
  const std::string& tempPath() const { return temp_; }
  const std::string& target() const { return target_; }
  // Renames the temporary file onto the target; throws graintwin::Error on failure.
  void commit();

 private:
  std::string target_;
  std::string temp_;
  bool committed_ = false;
};

// Writes `content` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace graintwin
