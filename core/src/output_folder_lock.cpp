#include "graintwin/core/output_folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "graintwin/core/error.h"
#include "graintwin/core/utc_time.h"

namespace graintwin {

namespace fs = std::filesystem;

namespace {

// This process's command line, arguments separated by spaces ("" where /proc is missing).
std::string commandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (char& c : text)
    if (c == '\0' || c == '\n') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (text.size() > 1000) text = text.substr(0, 1000) + "...";
  return text;
}

// What a refused run is told of the holder: "pid N: COMMAND, since T".
std::string readHolder(const std::string& lock_path) {
  std::ifstream in(lock_path);
  std::string line, pid, command, since;
  while (std::getline(in, line)) {
    if (line.rfind("pid ", 0) == 0) pid = line.substr(4);
    if (line.rfind("command ", 0) == 0) command = line.substr(8);
    if (line.rfind("started ", 0) == 0) since = line.substr(8);
  }
  if (pid.empty()) return "";
  std::string out = "pid " + pid;
  if (!command.empty()) out += ": " + command;
  if (!since.empty()) out += ", since " + since;
  return out;
}

void writeHolder(int fd, const std::string& lock_path) {
  std::ostringstream s;
  s << "pid " << ::getpid() << "\ncommand " << commandLine() << "\nstarted " << utcTimestampNow()
    << "\n";
  const std::string text = s.str();
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    throw Error("cannot write the lock file " + lock_path + ": " + std::strerror(errno),
                GT_CODE_LOCATION);
}

// True when `fd` is still the file at `path` (not unlinked by a releasing holder meanwhile).
bool stillAtPath(int fd, const std::string& path) {
  struct stat open_file {
  }, named{};
  return ::fstat(fd, &open_file) == 0 && ::stat(path.c_str(), &named) == 0 &&
         open_file.st_ino == named.st_ino && open_file.st_dev == named.st_dev;
}

// Creates `folder` (and its parents); returns whether it was missing. InputError at `option`.
bool createFolder(const fs::path& folder, const std::string& option) {
  std::error_code ec;
  if (fs::is_directory(folder, ec)) return false;
  const bool created = fs::create_directories(folder, ec);
  if (ec && !fs::is_directory(folder))
    GT_INPUT_ERROR((InputLocation{"", 0, 0, option}),
                   "cannot create the output folder '" + folder.string() + "': " + ec.message());
  return created;
}

// "out/" and "out" name the same folder; "." and ".." are taken as absolute paths.
fs::path withoutTrailingSlash(const std::string& path) {
  std::string s = path;
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  fs::path p(s);
  if (p.filename() == "." || p.filename() == "..") p = fs::absolute(p).lexically_normal();
  s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return fs::path(s);
}

}  // namespace

OutputFolderLock::OutputFolderLock(std::string lock_path, std::string folder, bool created_folder)
    : path_(std::move(lock_path)), folder_(created_folder ? std::move(folder) : std::string()) {}

OutputFolderLock OutputFolderLock::inFolder(const std::string& folder, const std::string& option) {
  const bool created = createFolder(folder, option);
  OutputFolderLock lock((fs::path(folder) / kOutputLockFile).string(), folder, created);
  lock.acquire(folder, option);
  return lock;
}

OutputFolderLock OutputFolderLock::beside(const std::string& target, const std::string& option) {
  const fs::path t = withoutTrailingSlash(target);
  const fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
  createFolder(parent, option);
  std::string name = ".";  // appended, not "." + string: GCC 12 warns falsely (-Wrestrict)
  name += t.filename().string();
  name += ".graintwin.lock";
  OutputFolderLock lock((parent / name).string(), "", false);
  lock.acquire(target, option);
  return lock;
}

void OutputFolderLock::acquire(const std::string& shown_folder, const std::string& option) {
  const InputLocation where{"", 0, 0, option};
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0 && errno == ENOENT) {  // a releasing holder removed the folder it had created
      createFolder(fs::path(path_).parent_path(), option);
      continue;
    }
    if (fd < 0)
      GT_INPUT_ERROR(where, "cannot create the lock file '" + path_ +
                                "' (one run per output folder): " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EINTR) continue;
      if (err == EWOULDBLOCK) {
        // The holder writes its pid just after taking the lock: give it a moment.
        std::string holder = readHolder(path_);
        for (int k = 0; k < 20 && holder.empty(); ++k) {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
          holder = readHolder(path_);
        }
        GT_INPUT_ERROR(where, "'" + shown_folder + "' is in use by another graintwin run (" +
                                  (holder.empty() ? "pid unknown" : holder) + "; lock file " +
                                  path_ +
                                  "): one run per output folder; wait for it to end or choose "
                                  "another folder");
      }
      warning_ = "cannot lock " + path_ + " (" + std::strerror(err) +
                 ": the file system does not support flock); going on without the lock, so "
                 "nothing stops another run from writing into the same folder";
      return;
    }
    if (!stillAtPath(fd, path_)) {  // locked a file its holder had just removed: start over
      ::close(fd);
      continue;
    }
    fd_ = fd;
    writeHolder(fd_, path_);
    return;
  }
  throw Error("could not take the lock file " + path_ + " in 100 attempts", GT_CODE_LOCATION);
}

OutputFolderLock::OutputFolderLock(OutputFolderLock&& other) noexcept
    : path_(std::move(other.path_)),
      folder_(std::move(other.folder_)),
      fd_(other.fd_),
      warning_(std::move(other.warning_)) {
  other.fd_ = -1;
  other.folder_.clear();
}

OutputFolderLock::~OutputFolderLock() {
  if (fd_ < 0) return;
  // Removed while still locked: a run that opened it meanwhile sees it gone and starts over.
  ::unlink(path_.c_str());
  ::close(fd_);
  if (!folder_.empty()) ::rmdir(folder_.c_str());  // only when empty
}

pid_t OutputFolderLock::holderPid(const std::string& lock_path) {
  std::ifstream in(lock_path);
  std::string word;
  long long pid = 0;
  if (in >> word >> pid && word == "pid" && pid > 0) return static_cast<pid_t>(pid);
  return 0;
}

}  // namespace graintwin
