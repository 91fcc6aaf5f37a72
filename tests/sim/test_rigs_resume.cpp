// Rig runs (`graintwin sim RIG --material M`) checkpoint and resume as plain configs do: a small
// slump killed (SIGKILL) in its fill phase and in its slump phase, a small hopper killed in its
// discharge, a small drum killed while sampling its surface and a drop test killed in its second
// drop, resumed with --resume, end with the
// same state hash, the same summary (every key but the wall-clock ones) and the same result.h5
// snapshots as an uninterrupted run; SIGTERM writes a checkpoint, a summary saying where it stopped
// and exits 1 saying how to resume;
// --resume without a checkpoint exits 2.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "output_test_util.h"

using namespace graintwin;
using graintwin::test::runGraintwin;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;
const std::string kMaterial = kRoot + "/datasets/materials/washed-coal-dry.toml";

// `graintwin sim RIG --material washed-coal-dry --set S... --threads 1`.
std::vector<std::string> rigArgs(const std::string& rig, const std::vector<std::string>& sets) {
  std::vector<std::string> args = {"sim", kRoot + "/datasets/rigs/" + rig, "--material", kMaterial};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  args.push_back("--threads");
  args.push_back("1");
  return args;
}

// A slump of 231 grains: 0.26 s of fill (17,000 steps), 0.4 s of slump (25,000 steps).
const std::vector<std::string> kSlump =
    rigArgs("slump-small.toml",
            {"tube.inner_diameter_mm=30", "tube.length_mm=80", "fill_height_mm=45",
             "fill.pour_region_height_mm=25", "base.diameter_mm=90", "base.catch_diameter_mm=200",
             "release.pivot_height_mm=200", "run.time_limit_s=0.4", "run.snapshot_interval_s=0.05",
             "fill.pour_rate_per_s=2000"});

// A small hopper: ~400 grains, 0.2 s of fill, 0.5 s of discharge (28,000 steps in all).
const std::vector<std::string> kHopper =
    rigArgs("hopper-small.toml",
            {"mu_r=0.05", "inner_diameter_mm=60", "opening_diameter_mm=30", "fill_height_mm=20",
             "wall_height_mm=80", "drop_height_mm=100", "platform.diameter_mm=200",
             "catch_diameter_mm=300", "snapshot_interval_s=0.05", "run.time_limit_s=0.5"});

// Three drops of a pair with 20,000 steps per collision (about 2 s each).
const std::vector<std::string> kDrop = rigArgs("drop-test.toml", {"run.collision_steps=20000"});

// A drum of 99 spheres whose surface is sampled every 0.05 s over 1.5 s (41,000 steps).
const std::vector<std::string> kDrum =
    rigArgs("drum-84mm.toml", {"particles.size_scale=7", "fill.fraction=0.3", "rpm=30",
                               "fill.settle_time_s=0.1", "measure.settle_time_s=0.2",
                               "measure.window_s=1.5", "measure.sample_interval_s=0.05"});

std::vector<std::string> withArgs(std::vector<std::string> args,
                                  const std::vector<std::string>& extra) {
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += " '" + a + "'";
  return s;
}

nlohmann::json summaryOf(const std::string& out) {
  return nlohmann::json::parse(test::readFile(out + "/summary.json"));
}

// summary.json without what depends on the wall clock or on the resume itself.
nlohmann::json comparable(nlohmann::json j) {
  for (const char* key : {"wall_time_s", "steps_per_s", "particle_steps_per_s", "fill_wall_time_s",
                          "slump_wall_time_s", "discharge_wall_time_s", "resumed_from_step"})
    j.erase(key);
  return j;
}

struct Reference {
  nlohmann::json summary;
  std::vector<std::pair<double, std::int64_t>> snapshots;
  size_t vtk_files = 0;
};

size_t vtkFiles(const std::string& out) {
  return test::filesContaining(out + "/vtk", "particles_").size();
}

// The uninterrupted run of `args`, once per rig and process.
const Reference& reference(const std::string& name, const std::vector<std::string>& args) {
  static std::map<std::string, Reference> done;
  if (auto it = done.find(name); it != done.end()) return it->second;
  const std::string dir = test::scratchDir("rig-resume-ref-" + name + std::to_string(::getpid()));
  const int rc = runGraintwin(joined(withArgs(args, {"-o", dir + "/out"})), dir + "/log.txt");
  INFO(test::readFile(dir + "/log.txt"));
  REQUIRE(rc == 0);
  // The progress names the phases; the time-step warning of summary.json reaches the terminal.
  const std::string log = test::readFile(dir + "/log.txt");
  CHECK_THAT(log, Catch::Contains("sim: fill ended at t = ") &&
                      Catch::Contains("warning: a collision at ") &&
                      Catch::Contains(" lasts only "));
  Reference r;
  r.summary = summaryOf(dir + "/out");
  CHECK(r.summary["time_step"]["warnings"].size() == 1);
  CHECK(r.summary["completed"] == true);
  CHECK(r.summary["resumed_from_step"].is_null());
  r.snapshots = test::snapshotList(dir + "/out");
  r.vtk_files = vtkFiles(dir + "/out");
  CHECK(r.snapshots.size() > 5);
  return done[name] = r;
}

// Resumes the run in `out` and checks that it ends as the uninterrupted one; returns its log.
std::string resumeAndCompare(const std::string& dir, const std::string& out,
                             const std::vector<std::string>& args, const Reference& ref) {
  const int rc =
      runGraintwin(joined(withArgs(args, {"-o", out, "--checkpoint-every-s", "0.05", "--resume"})),
                   dir + "/resume-log.txt");
  const std::string log = test::readFile(dir + "/resume-log.txt");
  INFO(log);
  REQUIRE(rc == 0);
  CHECK_THAT(log, Catch::Contains("sim: resumed from ") && Catch::Contains("checkpoint.bin"));
  const nlohmann::json summary = summaryOf(out);
  CHECK(summary["completed"] == true);
  CHECK(summary["state_hash"] == ref.summary["state_hash"]);
  CHECK(summary["resumed_from_step"].get<std::int64_t>() > 0);
  CHECK(comparable(summary) == comparable(ref.summary));
  CHECK(test::snapshotList(out) == ref.snapshots);
  CHECK(vtkFiles(out) == ref.vtk_files);
  CHECK(test::countOf(test::readFile(out + "/vtk/particles.pvd"), "<DataSet") ==
        ref.snapshots.size());
  CHECK_FALSE(std::filesystem::exists(out + "/checkpoint.bin"));
  CHECK_FALSE(std::filesystem::exists(out + "/snapshots.journal"));
  return log;
}

// Starts `args` -o OUT with checkpoints every 0.05 s, waits until `ready(log)` holds and a
// checkpoint was written after that, then sends `signal`; returns the exit status.
int interruptWhen(const std::vector<std::string>& args, const std::string& dir,
                  const std::string& out, const std::function<bool(const std::string&)>& ready,
                  int signal) {
  const std::string log = dir + "/log.txt";
  const pid_t pid =
      test::startGraintwin(withArgs(args, {"-o", out, "--checkpoint-every-s", "0.05"}), log);
  REQUIRE(pid > 0);
  size_t before = 0;
  const bool reached = test::waitFor(
      [&] {
        const std::string text = test::readFile(log);
        if (!ready(text)) return false;
        if (before == 0) before = test::countOf(text, "sim: checkpoint (periodic)") + 1;
        return test::countOf(text, "sim: checkpoint (periodic)") >= before;
      },
      60);
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  INFO(test::readFile(log));
  REQUIRE(reached);
  return status;
}

bool always(const std::string&) {
  return true;
}

}  // namespace

TEST_CASE("a slump killed in its fill phase resumes bit-identical", "[rigs][cli][checkpoint]") {
  const Reference& ref = reference("slump", kSlump);
  const std::string dir = test::scratchDir("rig-resume-fill");
  const int status = interruptWhen(kSlump, dir, dir + "/out", always, SIGKILL);
  REQUIRE(WIFSIGNALED(status));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/summary.json"));
  const std::string log = resumeAndCompare(dir, dir + "/out", kSlump, ref);
  CHECK_THAT(log, Catch::Contains("in the fill phase"));
}

TEST_CASE("a slump killed in its slump phase resumes bit-identical", "[rigs][cli][checkpoint]") {
  const Reference& ref = reference("slump", kSlump);
  const std::string dir = test::scratchDir("rig-resume-slump");
  const int status = interruptWhen(
      kSlump, dir, dir + "/out",
      [](const std::string& log) { return log.find("sim: fill ended") != std::string::npos; },
      SIGKILL);
  REQUIRE(WIFSIGNALED(status));
  const std::string log = resumeAndCompare(dir, dir + "/out", kSlump, ref);
  CHECK_THAT(log, Catch::Contains("in the slump phase"));
}

TEST_CASE("a hopper killed in its discharge resumes bit-identical", "[rigs][cli][checkpoint]") {
  const Reference& ref = reference("hopper", kHopper);
  const std::string dir = test::scratchDir("rig-resume-hopper");
  const int status = interruptWhen(
      kHopper, dir, dir + "/out",
      [](const std::string& log) { return log.find("sim: fill ended") != std::string::npos; },
      SIGKILL);
  REQUIRE(WIFSIGNALED(status));
  const std::string log = resumeAndCompare(dir, dir + "/out", kHopper, ref);
  CHECK_THAT(log, Catch::Contains("in the discharge phase"));
  // The observables a twin compares, from the resumed run.
  REQUIRE(ref.summary.contains("discharged_mass_kg"));
  CHECK(summaryOf(dir + "/out")["discharged_mass_kg"] == ref.summary["discharged_mass_kg"]);
}

TEST_CASE("a drum killed while sampling its surface resumes bit-identical",
          "[rigs][cli][checkpoint]") {
  const Reference& ref = reference("drum", kDrum);
  const std::string dir = test::scratchDir("rig-resume-drum");
  const int status = interruptWhen(
      kDrum, dir, dir + "/out",
      [](const std::string& log) { return log.find("sim: spin_up ended") != std::string::npos; },
      SIGKILL);
  REQUIRE(WIFSIGNALED(status));
  const std::string log = resumeAndCompare(dir, dir + "/out", kDrum, ref);
  CHECK_THAT(log, Catch::Contains("in the measure phase"));
  // The samples taken before the kill come back from the checkpoint: the same mean of as many.
  const nlohmann::json resumed = summaryOf(dir + "/out");
  CHECK(resumed["samples"] == ref.summary["samples"]);
  CHECK(resumed["samples"].get<double>() > 20);
  CHECK(resumed["dynamic_angle_deg"] == ref.summary["dynamic_angle_deg"]);
}

TEST_CASE("a drop test killed in its second drop resumes bit-identical",
          "[rigs][cli][checkpoint]") {
  const std::string dir = test::scratchDir("rig-resume-drop");
  REQUIRE(runGraintwin(joined(withArgs(kDrop, {"-o", dir + "/ref"})), dir + "/ref-log.txt") == 0);
  const nlohmann::json ref = summaryOf(dir + "/ref");
  REQUIRE(ref.contains("restitution"));
  const int status = interruptWhen(
      kDrop, dir, dir + "/out",
      [](const std::string& log) { return log.find("sim: impact ended") != std::string::npos; },
      SIGKILL);
  REQUIRE(WIFSIGNALED(status));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/summary.json"));
  const int rc = runGraintwin(
      joined(withArgs(kDrop, {"-o", dir + "/out", "--checkpoint-every-s", "0.05", "--resume"})),
      dir + "/resume-log.txt");
  const std::string log = test::readFile(dir + "/resume-log.txt");
  INFO(log);
  REQUIRE(rc == 0);
  CHECK_THAT(log, Catch::Contains("sim: resumed from ") && Catch::Contains("phase"));
  const nlohmann::json resumed = summaryOf(dir + "/out");
  CHECK(resumed["resumed_from_step"].get<std::int64_t>() > 0);
  // The first drop's result comes back from the checkpoint, the rest is stepped again.
  CHECK(resumed["restitution"] == ref["restitution"]);
  CHECK(resumed["restitution_std"] == ref["restitution_std"]);
  CHECK(resumed["state_hash"] == ref["state_hash"]);
  CHECK(comparable(resumed) == comparable(ref));
  CHECK_FALSE(std::filesystem::exists(dir + "/out/checkpoint.bin"));
}

TEST_CASE("SIGTERM on a drop test checkpoints and exits 1", "[rigs][cli][checkpoint]") {
  const std::string dir = test::scratchDir("rig-resume-drop-term");
  const int status = interruptWhen(kDrop, dir, dir + "/out", always, SIGTERM);
  INFO(test::readFile(dir + "/log.txt"));
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  const nlohmann::json stopped = summaryOf(dir + "/out");
  CHECK(stopped["completed"] == false);
  CHECK_THAT(stopped["phase"].get<std::string>(), Catch::Contains("of drop 1 of 3"));
  CHECK(std::filesystem::exists(dir + "/out/checkpoint.bin"));
}

TEST_CASE("SIGTERM on a rig run checkpoints, says how to resume and exits 1",
          "[rigs][cli][checkpoint]") {
  const Reference& ref = reference("slump", kSlump);
  const std::string dir = test::scratchDir("rig-resume-sigterm");
  const std::string out = dir + "/out";
  const int status = interruptWhen(kSlump, dir, out, always, SIGTERM);
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK_THAT(log, Catch::Contains("sim: checkpoint (SIGTERM) at t = ") &&
                      Catch::Contains("interrupted by SIGTERM") &&
                      Catch::Contains("continue with --resume"));
  REQUIRE(std::filesystem::exists(out + "/checkpoint.bin"));
  const nlohmann::json stopped = summaryOf(out);
  CHECK(stopped["completed"] == false);
  CHECK(stopped["stop_reason"] == "interrupted");
  CHECK(stopped["phase"].get<std::string>().size() > 0);
  CHECK_FALSE(std::filesystem::exists(out + "/result.h5"));
  resumeAndCompare(dir, out, kSlump, ref);
}

TEST_CASE("resuming a rig run without a checkpoint exits 2", "[rigs][cli][checkpoint]") {
  const std::string dir = test::scratchDir("rig-resume-none");
  const int rc =
      runGraintwin(joined(withArgs(kSlump, {"-o", dir + "/out", "--resume"})), dir + "/log.txt");
  const std::string log = test::readFile(dir + "/log.txt");
  INFO(log);
  CHECK(rc == 2);
  CHECK_THAT(log, Catch::Contains(dir + "/out/checkpoint.bin") &&
                      Catch::Contains("no checkpoint to resume from"));
  CHECK_THAT(log, !Catch::Contains("pouring"));  // refused before the scene is built
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
}
