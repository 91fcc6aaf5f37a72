#include "graintwin/core/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>

#include "graintwin/core/error.h"

namespace graintwin {

namespace {
std::atomic<unsigned> counter{0};
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  temp_ = target_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw Error("cannot rename " + temp_ + " to " + target_ + ": " + std::strerror(errno),
                GT_CODE_LOCATION);
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFile file(path);
  {
    std::ofstream out(file.tempPath(), std::ios::binary);
    if (!out) throw Error("cannot write " + file.tempPath() + ": " + std::strerror(errno), GT_CODE_LOCATION);
    out << content;
    out.close();
    if (!out) throw Error("write failed for " + file.tempPath(), GT_CODE_LOCATION);
  }
  file.commit();
}

}  // namespace graintwin
