// graintwin sim --checkpoint-every-s / --resume end to end: a run killed (SIGKILL) or stopped
// (SIGINT) mid-way and resumed ends in the same state as an uninterrupted one (state_hash in
// summary.json) with the same snapshots in result.h5 and vtk/; a changed config is refused.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "output_test_util.h"

using namespace graintwin;
using graintwin::test::runGraintwin;

namespace {

// The tiny scene in a tube, run long enough for a few seconds of stepping, with a snapshot
// every 50 ms.
std::string resumeConfig(double end_time_s) {
  return test::tinyTubeConfigToml(end_time_s);
}
constexpr double kEndTime = 2.0;  // s: 200,000 steps

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// Starts `graintwin sim CONFIG -o OUT --threads 1 extra...` in a child (stderr to `log`).
pid_t startSim(const std::string& config, const std::string& out, const std::string& log,
               const std::vector<std::string>& extra) {
  std::vector<std::string> args = {"sim", config, "-o", out, "--threads", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  return test::startGraintwin(args, log);
}

using test::waitFor;

nlohmann::json summaryOf(const std::string& out) {
  return nlohmann::json::parse(test::readFile(out + "/summary.json"));
}

// (time_s, step) of every snapshot in result.h5, in order.
std::vector<std::pair<double, std::int64_t>> snapshotsOf(const std::string& out) {
  test::H5File f(out + "/result.h5");
  std::vector<std::pair<double, std::int64_t>> list;
  if (f.id < 0) return list;
  const hid_t g = H5Gopen2(f.id, "/particles/snapshots", H5P_DEFAULT);
  H5G_info_t info{};
  H5Gget_info(g, &info);
  H5Gclose(g);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "%06llu", static_cast<unsigned long long>(k));
    const std::string path = std::string("/particles/snapshots/") + name;
    std::int64_t step = -1;
    const hid_t object = H5Oopen(f.id, path.c_str(), H5P_DEFAULT);
    const hid_t attr = H5Aopen(object, "step", H5P_DEFAULT);
    H5Aread(attr, H5T_NATIVE_INT64, &step);
    H5Aclose(attr);
    H5Oclose(object);
    list.emplace_back(test::readDoubleAttr(f.id, path, "time_s"), step);
  }
  return list;
}

// The last snapshot's positions.
std::vector<double> lastPositions(const std::string& out) {
  const auto list = snapshotsOf(out);
  test::H5File f(out + "/result.h5");
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", list.size() - 1);
  return test::readDataset<double>(f.id, std::string("/particles/snapshots/") + name + "/position",
                                   H5T_NATIVE_DOUBLE);
}

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

struct Reference {
  std::string hash;
  std::int64_t steps = 0;
  std::vector<std::pair<double, std::int64_t>> snapshots;
  std::vector<double> last_positions;
  size_t vtk_files = 0;
};

size_t vtkFiles(const std::string& out) {
  return test::filesContaining(out + "/vtk", "particles_").size();
}

// The uninterrupted run, once for all test cases.
const Reference& reference() {
  static const Reference ref = [] {
    // One directory per process: CTest runs each test case in its own process, in parallel.
    const std::string dir = test::scratchDir("cli-resume-reference-" + std::to_string(::getpid()));
    test::writeFile(dir + "/run.toml", resumeConfig(kEndTime));
    const int rc = runGraintwin(
        "sim " + quoted(dir + "/run.toml") + " -o " + quoted(dir + "/out") + " --threads 1",
        dir + "/log.txt");
    INFO(test::readFile(dir + "/log.txt"));
    REQUIRE(rc == 0);
    const auto summary = summaryOf(dir + "/out");
    Reference r;
    r.hash = summary["state_hash"].get<std::string>();
    r.steps = summary["steps"].get<std::int64_t>();
    CHECK(summary["resumed_from_step"].is_null());
    r.snapshots = snapshotsOf(dir + "/out");
    r.last_positions = lastPositions(dir + "/out");
    r.vtk_files = vtkFiles(dir + "/out");
    CHECK(r.snapshots.size() >= 41);  // t = 0, every 50 ms, the end
    return r;
  }();
  return ref;
}

// Resumes the run in `out` and checks that it ends as the uninterrupted one.
void resumeAndCompare(const std::string& dir, const std::string& out) {
  const Reference& ref = reference();
  const int rc = runGraintwin("sim " + quoted(dir + "/run.toml") + " -o " + quoted(out) +
                                  " --threads 1 --checkpoint-every-s 0.2 --resume",
                              dir + "/resume-log.txt");
  const std::string log = test::readFile(dir + "/resume-log.txt");
  INFO(log);
  REQUIRE(rc == 0);
  CHECK_THAT(log, Catch::Contains("sim: resumed from ") && Catch::Contains("checkpoint.bin"));
  const auto summary = summaryOf(out);
  CHECK(summary["completed"] == true);
  CHECK(summary["state_hash"] == ref.hash);
  CHECK(summary["steps"] == ref.steps);
  const std::int64_t from = summary["resumed_from_step"].get<std::int64_t>();
  CHECK(from > 0);
  CHECK(from < ref.steps);
  CHECK(summary["snapshots"] == ref.snapshots.size());
  CHECK(snapshotsOf(out) == ref.snapshots);
  CHECK(lastPositions(out) == ref.last_positions);
  CHECK(vtkFiles(out) == ref.vtk_files);
  CHECK(count(test::readFile(out + "/vtk/particles.pvd"), "<DataSet") == ref.snapshots.size());
  // Complete: nothing left to resume, no temporary files.
  CHECK_FALSE(std::filesystem::exists(out + "/checkpoint.bin"));
  CHECK_FALSE(std::filesystem::exists(out + "/snapshots.journal"));
  CHECK(test::filesContaining(out, ".tmp.").empty());
}

}  // namespace

TEST_CASE("a run killed with SIGKILL resumes from its last checkpoint bit-identical",
          "[sim][cli][checkpoint]") {
  const Reference& ref = reference();
  const std::string dir = test::scratchDir("cli-resume-kill");
  const std::string out = dir + "/out";
  test::writeFile(dir + "/run.toml", resumeConfig(kEndTime));
  const pid_t pid =
      startSim(dir + "/run.toml", out, dir + "/log.txt", {"--checkpoint-every-s", "0.2"});
  REQUIRE(pid > 0);
  const bool checkpointed =
      waitFor([&] { return std::filesystem::exists(out + "/checkpoint.bin"); }, 30);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // beyond it: work to lose
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  INFO(test::readFile(dir + "/log.txt"));
  REQUIRE(checkpointed);
  REQUIRE(WIFSIGNALED(status));
  REQUIRE_FALSE(std::filesystem::exists(out + "/summary.json"));  // killed before the end
  CHECK_FALSE(std::filesystem::exists(out + "/result.h5"));       // only its temporary file
  CHECK_THAT(test::readFile(dir + "/log.txt"),
             Catch::Contains("sim: checkpoint (periodic) at t = "));
  resumeAndCompare(dir, out);
  CHECK(ref.snapshots.size() > 2);
}

TEST_CASE("a run stopped by SIGINT checkpoints and resumes bit-identical",
          "[sim][cli][checkpoint]") {
  reference();
  const std::string dir = test::scratchDir("cli-resume-sigint");
  const std::string out = dir + "/out";
  test::writeFile(dir + "/run.toml", resumeConfig(kEndTime));
  // No periodic checkpoint: the one on SIGINT is what it resumes from.
  const pid_t pid = startSim(dir + "/run.toml", out, dir + "/log.txt", {});
  REQUIRE(pid > 0);
  // Interrupted once it has made progress (its second snapshot, step 5,000 of 200,000), not
  // after a fixed sleep: on a quiet machine the whole run takes about 0.5 s.
  const bool started =
      waitFor([&] { return std::filesystem::exists(out + "/vtk/particles_000005000.vtp"); }, 30);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  REQUIRE(started);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 1);
  CHECK_THAT(log, Catch::Contains("sim: checkpoint (SIGINT) at t = ") &&
                      Catch::Contains("continue with --resume"));
  CHECK(summaryOf(out)["stop_reason"] == "interrupted");
  CHECK(std::filesystem::exists(out + "/result.h5"));
  REQUIRE(std::filesystem::exists(out + "/checkpoint.bin"));
  resumeAndCompare(dir, out);
}

TEST_CASE("resume (--resume) refuses a checkpoint of another config and starts afresh without one",
          "[sim][cli][checkpoint]") {
  const std::string dir = test::scratchDir("cli-resume-changed");
  const std::string out = dir + "/out";
  test::writeFile(dir + "/run.toml", resumeConfig(kEndTime));
  const pid_t pid = startSim(dir + "/run.toml", out, dir + "/log.txt", {});
  REQUIRE(pid > 0);
  const bool started =
      waitFor([&] { return std::filesystem::exists(out + "/vtk/particles_000005000.vtp"); }, 30);
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(started);
  REQUIRE(std::filesystem::exists(out + "/checkpoint.bin"));
  const std::string summary_before = test::readFile(out + "/summary.json");

  // A --set override changes the configuration, as does an edit of the file.
  CHECK(runGraintwin("sim " + quoted(dir + "/run.toml") + " -o " + quoted(out) +
                         " --resume --set simulation.end_time_s=0.6",
                     dir + "/log-set.txt") == 2);
  const std::string log = test::readFile(dir + "/log-set.txt");
  INFO(log);
  CHECK_THAT(log, Catch::Contains("error: ") && Catch::Contains("checkpoint.bin") &&
                      Catch::Contains("different configuration"));
  test::writeFile(dir + "/run.toml", resumeConfig(kEndTime + 0.5));
  CHECK(runGraintwin("sim " + quoted(dir + "/run.toml") + " -o " + quoted(out) + " --resume",
                     dir + "/log-edit.txt") == 2);
  CHECK_THAT(test::readFile(dir + "/log-edit.txt"), Catch::Contains("different configuration"));
  // The refused attempts leave the interrupted run's outputs and checkpoint as they were.
  CHECK(test::readFile(out + "/summary.json") == summary_before);
  CHECK(std::filesystem::exists(out + "/checkpoint.bin"));
  CHECK(std::filesystem::exists(out + "/result.h5"));
  CHECK(test::filesContaining(out, ".tmp.").empty());

  // No checkpoint: --resume says so and runs from the start.
  const std::string fresh = dir + "/fresh";
  CHECK(runGraintwin("sim " + quoted(dir + "/run.toml") + " -o " + quoted(fresh) +
                         " --resume --threads 1 --set simulation.end_time_s=0.01",
                     dir + "/log-fresh.txt") == 0);
  CHECK_THAT(test::readFile(dir + "/log-fresh.txt"),
             Catch::Contains("no checkpoint") && Catch::Contains("starting from the beginning"));
  CHECK(summaryOf(fresh)["resumed_from_step"].is_null());
}
