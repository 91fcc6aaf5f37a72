// core's OutputFolderLock in one process: flock(2) locks belong to the open file, so a second
// lock of the same folder from this process is refused as another run's would be.
#include <unistd.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>

#include "graintwin/core/error.h"
#include "graintwin/core/output_folder_lock.h"

using namespace graintwin;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::current_path() / ("lock-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string refusal(const std::function<void()>& take) {
  try {
    take();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a folder lock is exclusive, names its holder and goes with it", "[core][lock]") {
  const fs::path dir = scratch("in-folder");
  const fs::path out = dir / "a" / "out";
  const std::string lock_file = (out / kOutputLockFile).string();
  {
    const OutputFolderLock lock = OutputFolderLock::inFolder(out.string(), "-o");
    REQUIRE(lock.held());
    CHECK(lock.warning().empty());
    CHECK(lock.path() == lock_file);
    CHECK(fs::is_directory(out));
    CHECK(OutputFolderLock::holderPid(lock_file) == ::getpid());
    const std::string second = refusal([&] { OutputFolderLock::inFolder(out.string(), "-o"); });
    CHECK(second.find("'-o': '" + out.string() + "' is in use by another graintwin run (pid " +
                      std::to_string(::getpid()) + ": ") == 0);
    CHECK(second.find("one run per output folder") != std::string::npos);
    // "out/" is the same folder.
    CHECK_FALSE(refusal([&] { OutputFolderLock::inFolder(out.string() + "/", "-o"); }).empty());
  }
  // Released: its lock file removed and the folder it created (left empty) with it.
  CHECK_FALSE(fs::exists(lock_file));
  CHECK_FALSE(fs::exists(out));
  CHECK(fs::is_directory(dir / "a"));  // a parent it created is kept
  {
    const OutputFolderLock lock = OutputFolderLock::inFolder(out.string(), "-o");
    std::ofstream(out / "summary.json") << "{}";
  }
  CHECK(fs::exists(out / "summary.json"));  // a folder with outputs stays
  CHECK_FALSE(fs::exists(lock_file));
  fs::remove_all(dir);
}

TEST_CASE("a lock file left by a killed run is taken over", "[core][lock]") {
  const fs::path dir = scratch("stale");
  fs::create_directories(dir);
  const std::string lock_file = (dir / kOutputLockFile).string();
  std::ofstream(lock_file) << "pid 999999\ncommand graintwin sim gone.toml -o x\n";
  CHECK(OutputFolderLock::holderPid(lock_file) == 999999);
  {
    const OutputFolderLock lock = OutputFolderLock::inFolder(dir.string(), "--output");
    CHECK(lock.held());
    CHECK(OutputFolderLock::holderPid(lock_file) == ::getpid());
    std::ifstream in(lock_file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("gone.toml") == std::string::npos);  // rewritten, not appended
    CHECK(text.find("\ncommand ") != std::string::npos);
    CHECK(text.find("\nstarted ") != std::string::npos);
  }
  CHECK(fs::is_directory(dir));  // it existed before
  fs::remove_all(dir);
}

TEST_CASE("a lock beside a target replaced as a whole", "[core][lock]") {
  const fs::path dir = scratch("beside");
  const fs::path target = dir / "recording";
  const std::string lock_file = (dir / ".recording.graintwin.lock").string();
  {
    const OutputFolderLock lock = OutputFolderLock::beside(target.string(), "-o");
    CHECK(lock.path() == lock_file);
    CHECK_FALSE(fs::exists(target));  // the target itself is not created
    const std::string second =
        refusal([&] { OutputFolderLock::beside(target.string() + "/", "-o"); });
    CHECK(second.find("is in use by another graintwin run (pid " + std::to_string(::getpid())) !=
          std::string::npos);
    // The target renamed away and back (what make-synthetic does) keeps it locked.
    fs::create_directories(target);
    fs::rename(target, dir / "aside");
    CHECK_FALSE(refusal([&] { OutputFolderLock::beside(target.string(), "-o"); }).empty());
  }
  CHECK_FALSE(fs::exists(lock_file));
  const OutputFolderLock again = OutputFolderLock::beside(target.string(), "-o");
  CHECK(again.held());
  fs::remove_all(dir);
}
