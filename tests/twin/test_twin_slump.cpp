// graintwin twin end to end on a small synthetic slump recording (made here by
// makeSyntheticSlump with the simulator and the renderer): with the parameters that made it the
// metrics show agreement to within the vision method's error; with a wrong mu_r they show the
// pile flatter and lower by about what the particles say (truth.json of the recording).
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/twin/synthetic.h"
#include "graintwin/twin/twin_run.h"

using namespace graintwin;
namespace fs = std::filesystem;

namespace {

const std::string kSource = GRAINTWIN_SOURCE_DIR;

fs::path scratch() {
  static const fs::path dir =
      fs::temp_directory_path() / ("graintwin-test-twin-" + std::to_string(::getpid()));
  return dir;
}

// The recording every case of this file uses: the small rig as bundled (40 mm tube filled to
// 80 mm, about 730 spheres), seed 7, made once.
const fs::path& recording() {
  static const fs::path dir = [] {
    const fs::path d = scratch() / "slump-recording";
    fs::remove_all(d);
    twin::SyntheticOptions o;
    o.rig = kSource + "/datasets/rigs/slump-small.toml";
    o.material = kSource + "/datasets/materials/washed-coal-dry.toml";
    o.seed = 7;
    o.threads = 1;
    o.output = d.string();
    o.command_line = "test_twin";
    const auto r = twin::makeSyntheticSlump(o);
    std::printf("synthetic recording: %d frames, release frame %d, %ju KiB, %.1f s wall\n",
                r.frames, r.release_frame, r.png_bytes / 1024, r.wall_time);
    return d;
  }();
  return dir;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

const compare::Metric& metric(const std::vector<compare::Metric>& ms, const std::string& key) {
  for (const auto& m : ms)
    if (m.key == key) return m;
  FAIL("no metric " << key);
  throw;
}

// One replicate unless asked: these cases check the pipeline on one run (the replicates'
// spread: test_twin_replicates.cpp).
twin::TwinResult twinOf(const std::string& out, const std::vector<std::string>& overrides,
                        size_t replicates = 1) {
  twin::TwinOptions t;
  t.replicates = replicates;
  t.experiment = recording().string();
  t.output = (scratch() / out).string();
  t.overrides = overrides;
  t.threads = 1;
  t.rigs_dir = kSource + "/datasets/rigs";
  const auto r = twin::runTwin(t);
  for (const auto& m : r.comparison.metrics)
    std::printf("  %s %-32s %9.3f %s\n", out.c_str(), m.key.c_str(), m.value * m.scale,
                m.unit.c_str());
  for (const auto& m : r.comparison.vision_error)
    std::printf("  %s vision error %-19s %9.3f %s\n", out.c_str(), m.key.c_str(), m.value * m.scale,
                m.unit.c_str());
  std::printf("  %s wall %.1f s (simulation %.1f s)\n", out.c_str(), r.wall_time,
              r.simulation_wall_time);
  return r;
}

}  // namespace

TEST_CASE("twin of a synthetic recording with the parameters that made it agrees", "[twin][slow]") {
  const auto r = twinOf("same", {});
  const auto& ms = r.comparison.metrics;
  CHECK(metric(ms, "profile_rmse_mm").value < 2e-3);
  CHECK(std::abs(metric(ms, "angle_left_difference_deg").value) < 1 * units::deg);
  CHECK(std::abs(metric(ms, "angle_right_difference_deg").value) < 1 * units::deg);
  // The vision method's own error (rendered + vision against the particles) is reported.
  CHECK(metric(r.comparison.vision_error, "profile_rmse_mm").value < 2e-3);
  REQUIRE(r.comparison.simulation_rendered);
  CHECK(r.comparison.simulation_rendered->label == "simulation (particles)");
  // The outputs exist and metrics.json holds what the comparison holds.
  CHECK(fs::is_regular_file(r.report_html));
  REQUIRE(fs::is_regular_file(r.metrics_json));
  REQUIRE_FALSE(r.figures.empty());
  for (const auto& f : r.figures) CHECK(fs::file_size(f) > 1000);
  const auto j = readJson(r.metrics_json);
  CHECK(j.dump().find("profile_rmse_mm") != std::string::npos);
  // The experiment's angle read by vision matches the particles of the run that made it within
  // the vision method's error on a pile of ~5 mm grains (fit standard error ~1 deg).
  const auto truth = readJson(recording() / "truth.json");
  const auto& left = metric(ms, "angle_left_difference_deg");
  REQUIRE(left.experiment);
  CHECK(*left.experiment / units::deg == Approx(truth["angle_left_deg"].get<double>()).margin(2.0));
}

TEST_CASE("twin with a wrong mu_r shows a flatter, lower pile by the right amount",
          "[twin][slow]") {
  // mu_r 0.005 instead of the recording's 0.1. On this small rig (a pile of ~300 grains of
  // ~5 mm) one run's mean flank angle scatters by 2-3 deg with the realisation (seen over four
  // seeds: -0.9 to -6.7 deg by vision, -3.0 to -7.3 deg from the particles), so the angle is
  // judged on the mean of three simulation seeds; the height drop (seen -26 to -35 %) on each.
  const auto truth = readJson(recording() / "truth.json");
  const double truth_angle = truth["angle_of_repose_deg"].get<double>() * units::deg;
  double mean_sum = 0, expected_sum = 0;
  const int seeds = 3;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto r = twinOf("mu_r_low_" + std::to_string(seed),
                          {"mu_r=0.005", "run.seed=" + std::to_string(seed)});
    const auto& ms = r.comparison.metrics;
    // Angle of repose: the mean of the flanks (one flank can be off by a degree or two alone).
    const double mean = 0.5 * (metric(ms, "angle_left_difference_deg").value +
                               metric(ms, "angle_right_difference_deg").value);
    // The difference the particles of both runs give (the rig's own measurements, no image).
    const auto& particles = r.comparison.simulation_rendered->pile;
    REQUIRE(particles);
    REQUIRE(particles->angle_left);
    REQUIRE(particles->angle_right);
    const double expected =
        0.5 * (particles->angle_left->value + particles->angle_right->value) - truth_angle;
    std::printf("seed %d: mean angle difference %.2f deg, from the particles %.2f deg\n", seed,
                mean / units::deg, expected / units::deg);
    mean_sum += mean;
    expected_sum += expected;
    // metrics.json keeps every override (both of --set), in order.
    const auto overrides = readJson(r.metrics_json)["simulation"]["parameters"]["override"];
    REQUIRE(overrides.is_array());
    const std::string all = overrides.dump();
    CHECK(all.find("material:particle_particle.rolling_friction=0.005") != std::string::npos);
    CHECK(all.find("rig:run.seed=" + std::to_string(seed)) != std::string::npos);
    CHECK(all.find("rig:fill.height_mm=80") != std::string::npos);  // the manifest's, first
    const auto& height = metric(ms, "pile_height_error_rel");
    CHECK(height.value < -0.15);
    CHECK(height.verdict == compare::Verdict::fail);
    CHECK(metric(ms, "profile_rmse_mm").value > 2e-3);
  }
  const double mean = mean_sum / seeds, expected = expected_sum / seeds;
  // Right sign, from the particles clearly (the seed's trend, rigs.md: a much smaller mu_r
  // gives a flatter pile) and by vision.
  CHECK(expected < -2 * units::deg);
  CHECK(mean < 0);
  // Right size: vision's difference equals the particles' within the vision method's error on
  // piles of ~5 mm grains (2 deg, as for the experiment above).
  CHECK(mean / units::deg == Approx(expected / units::deg).margin(2.0));
}

TEST_CASE("twin refuses bad input with its location", "[twin]") {
  const fs::path bad = scratch() / "bad";
  fs::remove_all(bad);
  fs::create_directories(bad);
  twin::TwinOptions t;
  t.experiment = bad.string();
  t.output = (scratch() / "bad-out").string();
  CHECK_THROWS_AS(twin::runTwin(t), InputError);  // no manifest.toml
  t.experiment = (bad / "nothing.h5").string();
  CHECK_THROWS_AS(twin::runTwin(t), InputError);
  // Refused before any simulation runs, at the manifest key.
  t.material = kSource + "/datasets/materials/washed-coal-dry.toml";
  t.rigs_dir = kSource + "/datasets/rigs";
  {
    std::ofstream m(bad / "manifest.toml");
    m << "schema_version = 1\n[experiment]\nid = \"d\"\ndate = \"2026-12-14\"\n[rig]\n"
         "type = \"rotating_drum\"\n[rig.drum]\ndiameter_mm = 84\ndepth_mm = 30\n"
         "rotation_rpm = 10\nfill_fraction = 0.4\n[material]\nname = \"coal\"\n";
  }
  t.experiment = bad.string();
  // A drum needs its image (the drum twin, docs/twin.md); a drop test has no twin.
  CHECK_THROWS_WITH(twin::runTwin(t), Catch::Contains("'files.averaged_image'"));
  {
    std::ofstream m(bad / "manifest.toml");
    m << "schema_version = 1\n[experiment]\nid = \"d\"\ndate = \"2026-12-14\"\n[rig]\n"
         "type = \"drop_test\"\n[rig.drop]\nheight_mm = 300\n[material]\nname = \"coal\"\n";
  }
  CHECK_THROWS_WITH(twin::runTwin(t), Catch::Contains("'rig.type'"));
  t.experiment = kSource + "/datasets/examples/slump-synthetic";  // no camera.origin_px
  CHECK_THROWS_WITH(twin::runTwin(t), Catch::Contains("'camera.origin_px'"));
  t.experiment = recording().string();
  t.overrides = {"no_such_key=1"};
  CHECK_THROWS_WITH(twin::runTwin(t), Catch::Contains("no_such_key"));
}

TEST_CASE("twin of a synthetic hopper recording with the parameters that made it agrees",
          "[twin][slow][hopper]") {
  const fs::path dir = scratch() / "hopper-recording";
  fs::remove_all(dir);
  twin::SyntheticOptions o;
  o.rig = kSource + "/datasets/rigs/hopper-small.toml";
  o.material = kSource + "/datasets/materials/washed-coal-dry.toml";
  o.overrides = {"fill.height_mm=30"};  // ~900 spheres
  o.seed = 2;
  o.threads = 1;
  o.output = dir.string();
  o.command_line = "test_twin";
  twin::makeSyntheticHopper(o);
  twin::TwinOptions t;
  t.experiment = dir.string();
  t.output = (scratch() / "hopper-out").string();
  t.rigs_dir = kSource + "/datasets/rigs";
  t.replicates = 2;  // seeds 2 and 3, side by side on two cores
  const auto r = twin::runTwin(t);
  const auto& ms = r.comparison.metrics;
  for (const auto& m : ms)
    std::printf("  hopper %-28s %9.4f %s (seed 2 alone %9.4f, spread %9.4f)\n", m.key.c_str(),
                m.value * m.scale, m.unit.c_str(),
                m.replicates ? m.replicates->values[0] * m.scale : 0.0,
                m.replicates ? m.replicates->spread.spread * m.scale : 0.0);
  // The first replicate is the same run as the recording: only the load cell's tare and noise
  // (5 mN) and the lab analysis of the logged signal stand between them. (The mean of seeds 2
  // and 3 is not: seed 3's flow rate was 28 % lower on this 900-sphere fill.)
  auto first = [&](const std::string& key) {
    const compare::Metric& m = metric(ms, key);
    REQUIRE(m.replicates);
    return m.replicates->values[0];
  };
  CHECK(first("force_time_nrmse") < 0.05);
  CHECK(std::abs(first("discharged_mass_error_rel")) < 0.02);
  CHECK(std::abs(first("mass_flow_rate_error_rel")) < 0.10);
  CHECK(fs::is_regular_file(r.report_html));
  CHECK(fs::is_regular_file(r.metrics_json));
  // Two replicates: the force band, each metric's spread over both, the seeds named.
  CHECK(r.seeds == std::vector<std::uint64_t>{2, 3});
  CHECK(r.comparison.replicates == 2);
  REQUIRE(r.comparison.force_band);
  CHECK(r.comparison.force_band->replicates == 2);
  for (const auto& m : ms) {
    INFO(m.key);
    REQUIRE(m.replicates);
    CHECK(m.replicates->values.size() == 2);
    CHECK(m.replicates->spread.combined_uncertainty >= m.replicates->spread.spread);
  }
  // The load-cell recording is not called a rendering, and the report has no empty images
  // section (a hopper recording has no frames).
  CHECK(r.comparison.experiment.provenance.kind ==
        "synthetic recording (simulator + load-cell model)");
  std::ifstream in(r.report_html);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(html.find("Images at matching times") == std::string::npos);
  CHECK(html.find("class='band'") != std::string::npos);
  CHECK(html.find("min-max of 2 replicates") != std::string::npos);
  const auto j = readJson(r.metrics_json);
  CHECK(j["simulation_replicates"] == 2);
  CHECK(j["metrics"]["force_time_nrmse"]["replicates"]["n"] == 2);
}
