// One run per output folder, end to end (app/output_directory.h, core's OutputFolderLock): a
// second `graintwin sim` into a folder another run holds exits 2 naming the holder's pid while
// the first completes; a killed run leaves no stale lock; a rerun into a finished folder, killed
// early, leaves no summary.json saying completed: true; a bad --set value is blamed on --set.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "graintwin/core/output_folder_lock.h"
#include "output_test_util.h"

using namespace graintwin;
using graintwin::test::runGraintwin;

namespace {

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

constexpr double kLongEnd = 2.0;    // s: 200,000 steps, seconds of stepping
constexpr double kShortEnd = 0.01;  // s: 1,000 steps

using test::waitFor;

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

struct Scene {
  std::string dir, long_config, short_config, out;
};

Scene scene(const std::string& name) {
  Scene s;
  s.dir = test::scratchDir(name + "-" + std::to_string(::getpid()));
  s.long_config = s.dir + "/long.toml";
  s.short_config = s.dir + "/short.toml";
  s.out = s.dir + "/out";
  test::writeFile(s.long_config, test::tinyTubeConfigToml(kLongEnd));
  test::writeFile(s.short_config, test::tinyTubeConfigToml(kShortEnd));
  return s;
}

pid_t startLong(const Scene& s, const std::string& log) {
  return test::startGraintwin({"sim", s.long_config, "-o", s.out, "--threads", "1"}, log);
}

int runShort(const Scene& s, const std::string& log) {
  return runGraintwin("sim " + quoted(s.short_config) + " -o " + quoted(s.out) + " --threads 1",
                      log);
}

// True once `pid` has written its pid into the folder's lock file.
bool holdsLock(const std::string& out, pid_t pid) {
  return OutputFolderLock::holderPid(out + "/" + kOutputLockFile) == pid;
}

}  // namespace

TEST_CASE("a second sim into a folder in use exits 2 naming the holder, the first completes",
          "[cli][lock]") {
  const Scene s = scene("cli-lock-two");
  const pid_t first = startLong(s, s.dir + "/first.txt");
  REQUIRE(first > 0);
  REQUIRE(waitFor([&] { return holdsLock(s.out, first); }, 20));
  const int rc = runShort(s, s.dir + "/second.txt");
  const std::string second_log = test::readFile(s.dir + "/second.txt");
  INFO(second_log);
  CHECK(rc == 2);
  CHECK_THAT(second_log, Catch::Contains("is in use by another graintwin run (pid " +
                                         std::to_string(first) + ": "));
  CHECK_THAT(second_log, Catch::Contains("long.toml"));  // the holder's command
  const int first_rc = waitExit(first);
  INFO(test::readFile(s.dir + "/first.txt"));
  REQUIRE(first_rc == 0);
  const auto summary = nlohmann::json::parse(test::readFile(s.out + "/summary.json"));
  CHECK(summary["completed"] == true);
  CHECK(summary["simulated_time_s"].get<double>() == Approx(kLongEnd).margin(1e-9));
  // Released at the end: the lock file is gone and the next run takes the folder.
  CHECK_FALSE(std::filesystem::exists(s.out + "/" + kOutputLockFile));
  CHECK(runShort(s, s.dir + "/third.txt") == 0);
}

TEST_CASE("a killed sim leaves no stale lock: the next run into its folder succeeds",
          "[cli][lock]") {
  const Scene s = scene("cli-lock-killed");
  const pid_t first = startLong(s, s.dir + "/first.txt");
  REQUIRE(first > 0);
  REQUIRE(waitFor([&] { return holdsLock(s.out, first); }, 20));
  ::kill(first, SIGKILL);
  CHECK(waitExit(first) == -SIGKILL);
  CHECK(std::filesystem::exists(s.out + "/" + kOutputLockFile));  // the file stays, unlocked
  const int rc = runShort(s, s.dir + "/second.txt");
  INFO(test::readFile(s.dir + "/second.txt"));
  REQUIRE(rc == 0);
  const auto summary = nlohmann::json::parse(test::readFile(s.out + "/summary.json"));
  CHECK(summary["completed"] == true);
  CHECK(summary["simulated_time_s"].get<double>() == Approx(kShortEnd).margin(1e-9));
}

TEST_CASE("a rerun into a finished folder, killed early, leaves no completed summary.json",
          "[cli][lock]") {
  const Scene s = scene("cli-lock-rerun");
  REQUIRE(runShort(s, s.dir + "/first.txt") == 0);
  REQUIRE(nlohmann::json::parse(test::readFile(s.out + "/summary.json"))["completed"] == true);
  const std::string log = s.dir + "/rerun.txt";
  const pid_t rerun = startLong(s, log);
  REQUIRE(rerun > 0);
  // Killed once it is stepping (its start line is out, its first snapshot written).
  REQUIRE(
      waitFor([&] { return test::readFile(log).find(" particles, ") != std::string::npos; }, 20));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(rerun, SIGKILL);
  CHECK(waitExit(rerun) == -SIGKILL);
  INFO(test::readFile(log));
  CHECK_FALSE(std::filesystem::exists(s.out + "/summary.json"));
}

TEST_CASE("a plain config refused for bad input leaves no folder behind", "[cli][lock]") {
  const Scene s = scene("cli-lock-bad-input");
  test::writeFile(s.dir + "/bad.toml", "[simulation]\ndt_s = -1\n");
  CHECK(runGraintwin("sim " + quoted(s.dir + "/bad.toml") + " -o " + quoted(s.out),
                     s.dir + "/log.txt") == 2);
  CHECK_FALSE(std::filesystem::exists(s.out));  // created for the lock, removed with it
}

TEST_CASE("a bad --set value of a plain config is blamed on the --set argument", "[cli][set]") {
  const Scene s = scene("cli-set-value");
  const std::string log = s.dir + "/log.txt";
  const int rc = runGraintwin("sim " + quoted(s.short_config) + " -o " + quoted(s.out) +
                                  " --set simulation.end_time_s=soon",
                              log);
  const std::string text = test::readFile(log);
  INFO(text);
  CHECK(rc == 2);
  CHECK_THAT(text,
             Catch::Contains("--set simulation.end_time_s=soon (overriding " + s.short_config +
                             "): 'simulation.end_time_s': expected a "
                             "number, found a string"));
}
