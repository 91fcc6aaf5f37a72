// The run driver (sim/run_driver.h): phases in order with their begin/done/finish hooks,
// progress per phase with the phase's own fraction, stop requests with a checkpoint of the run
// state, and a run resumed from that checkpoint (in either phase) ending bit-identical to an
// uninterrupted one, with the phases' own state restored; a checkpoint of another phase list
// and one of an older format are refused.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "graintwin/core/state_hash.h"
#include "graintwin/sim/checkpoint.h"
#include "graintwin/sim/run_driver.h"
#include "graintwin/sim/simulation.h"

using namespace graintwin;
using namespace graintwin::sim;

namespace {

// Spheres dropped onto a floor that starts to rise in phase "lift" (its motion set in begin,
// as a rig sets its release): two phases, a counter kept in the rig state.
SimulationDef dropScene() {
  SimulationDef d;
  d.dt = 2e-5;
  d.end_time = 0.03;  // the "settle" phase's limit (1500 steps)
  d.seed = 3;
  d.domain_min = {-0.05, -0.05, -0.05};
  d.domain_max = {0.05, 0.05, 0.1};
  d.materials = {{"grain", 1e7, 0.3, 1500}, {"steel", 2e11, 0.3, 7800}};
  d.interactions = {{"grain", "grain", 0.5, 0.1, 0.5}, {"grain", "steel", 0.5, 0.1, 0.5}};
  LatticeFillDef fill;
  fill.material = "grain";
  fill.count = 40;
  fill.size.radius = 2e-3;
  fill.region_min = {-0.01, -0.01, 0.003};
  fill.region_max = {0.01, 0.01, 0.03};
  fill.velocity_jitter = 0.05;
  d.fills = {fill};
  WallDef floor;
  floor.name = "floor";
  floor.material = "steel";
  floor.normal = {0, 0, 1};
  d.walls = {floor};
  return d;
}

struct TwoPhaseRun {
  double lift_start = -1;    // s, kept in the rig state
  std::int64_t counted = 0;  // sum over the lift's steps of the spheres near the floor, rig state
  std::vector<std::string> phases_seen;
  RunDriver driver;
  TwoPhaseRun()
      : driver({settlePhase(), liftPhase()}, {[this](StateBytesWriter& w) {
                                                w.pod(lift_start);
                                                w.pod(counted);
                                              },
                                              [this](StateBytesReader& r) {
                                                r.pod(lift_start);
                                                r.pod(counted);
                                              }}) {}
  RunPhase settlePhase() {
    RunPhase p;
    p.name = "settle";
    p.end_time = [](const Simulation& s) { return s.def().end_time; };
    p.finish = [this](Simulation&) { phases_seen.push_back("settle"); };
    return p;
  }
  RunPhase liftPhase() {
    RunPhase p;
    p.name = "lift";
    p.begin = [this](Simulation& s) {
      lift_start = s.time();
      MotionSegmentDef up;
      up.start = s.time();
      up.end = s.time() + 1;
      up.velocity = {0, 0, 0.05};
      s.setWallMotion(0, {up});
    };
    p.end_time = [this](const Simulation&) { return lift_start + 0.01; };
    p.done = [this](Simulation& s) {
      for (const Vec3& x : s.particles().position) counted += x.z < 0.0045 ? 1 : 0;
      return false;
    };
    p.finish = [this](Simulation&) { phases_seen.push_back("lift"); };
    return p;
  }
};

}  // namespace

TEST_CASE("the driver runs the phases in order and reports each phase's own fraction",
          "[sim][checkpoint][driver]") {
  Simulation s(dropScene());
  TwoPhaseRun run;
  RunControl c;
  c.progress_every = 50;
  std::vector<PhaseProgress> seen;
  c.progress = [&](const Simulation&, const PhaseProgress& p) { seen.push_back(p); };
  CHECK(run.driver.run(s, c) == DriverStop::completed);
  CHECK(run.phases_seen == std::vector<std::string>{"settle", "lift"});
  CHECK(run.lift_start == Approx(0.03).margin(2e-5));
  CHECK(s.time() == Approx(run.lift_start + 0.01).margin(2e-5));
  REQUIRE(seen.size() > 4);
  CHECK(seen.front().phase == "settle");
  CHECK(seen.front().count == 2);
  CHECK(seen.back().phase == "lift");
  CHECK(seen.back().phase_end);
  CHECK(seen.back().fraction == 1.0);
  // Each phase counts its own share: the lift's first report is near 0 again.
  for (size_t k = 1; k < seen.size(); ++k)
    if (seen[k].phase == "lift" && seen[k - 1].phase == "settle") {
      CHECK(seen[k].fraction < 0.2);
      CHECK(seen[k].start_time == Approx(0.03).margin(2e-5));
    }
  for (const auto& p : seen) CHECK((p.fraction >= 0 && p.fraction <= 1));
}

TEST_CASE("a run stopped in either phase resumes from its checkpoint bit-identical",
          "[sim][checkpoint][driver]") {
  Simulation straight(dropScene());
  TwoPhaseRun reference;
  REQUIRE(reference.driver.run(straight, {}) == DriverStop::completed);
  REQUIRE(reference.counted > 0);
  const std::string path = "run-driver-checkpoint.bin";
  // 700 steps: in "settle" (1500 steps long); 1700: in "lift".
  for (std::int64_t stop_at : {700, 1700}) {
    {
      Simulation first(dropScene());
      TwoPhaseRun run;
      RunControl c;
      c.stop_requested = [&] { return first.stepCount() >= stop_at; };
      c.checkpoint = [&](Simulation& s, const std::string& state, const char* why) {
        CHECK(std::string(why) == "stop");
        s.saveCheckpoint(path, "two phases", state);
      };
      REQUIRE(run.driver.run(first, c) == DriverStop::interrupted);
      CHECK(run.driver.phaseName() == (stop_at < 1500 ? "settle" : "lift"));
    }
    Simulation resumed(dropScene());
    TwoPhaseRun run;
    RunControl c;
    c.resume = [&](Simulation& s) {
      std::string state;
      s.loadCheckpoint(path, "two phases", &state);
      CHECK(runStatePhase(state) == (stop_at < 1500 ? "settle" : "lift"));
      return state;
    };
    REQUIRE(run.driver.run(resumed, c) == DriverStop::completed);
    CHECK(run.driver.resumedFromStep() == stop_at);
    CHECK(resumed.stepCount() == straight.stepCount());
    CHECK(resumed.stateHash().value() == straight.stateHash().value());
    CHECK(run.lift_start == reference.lift_start);
    CHECK(run.counted == reference.counted);
    // A resumed run does not begin the phase it resumed in again.
    CHECK(run.phases_seen.back() == "lift");
  }
  std::filesystem::remove(path);
}

TEST_CASE("a checkpoint of another phase list or an older format is refused",
          "[sim][checkpoint][driver]") {
  const std::string path = "run-driver-foreign.bin";
  Simulation s(dropScene());
  RunPhase only;
  only.name = "run";
  only.end_time = [](const Simulation& sim) { return sim.def().end_time; };
  RunDriver plain({only});
  RunControl stop;
  stop.stop_requested = [&] { return s.stepCount() >= 10; };
  stop.checkpoint = [&](Simulation& sim, const std::string& state, const char*) {
    sim.saveCheckpoint(path, "fp", state);
  };
  REQUIRE(plain.run(s, stop) == DriverStop::interrupted);

  Simulation t(dropScene());
  TwoPhaseRun other;
  RunControl resume;
  resume.checkpoint_path = path;
  resume.resume = [&](Simulation& sim) {
    std::string state;
    sim.loadCheckpoint(path, "fp", &state);
    return state;
  };
  CHECK_THROWS_WITH(other.driver.run(t, resume),
                    Catch::Contains("phases (run)") && Catch::Contains("(settle, lift)"));

  // The same file with format version 5 (before the run state): refused, saying so.
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::uint32_t old_version = 5;
  std::memcpy(bytes.data() + 8, &old_version, sizeof old_version);
  bytes.resize(bytes.size() - 8);
  StateHash h;
  h.addBytes(bytes.data(), bytes.size());
  const std::uint64_t sum = h.value();
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  std::ofstream(path, std::ios::binary) << bytes;
  Simulation u(dropScene());
  CHECK_THROWS_WITH(u.loadCheckpoint(path, "fp"),
                    Catch::Contains("format version 5 (an older graintwin)") &&
                        Catch::Contains("reads " + std::to_string(kCheckpointVersion)) &&
                        Catch::Contains("without --resume"));
  std::filesystem::remove(path);
}
