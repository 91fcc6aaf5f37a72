// The scatter, stated (issue 19): a slump-small recording made with mu_s 0.3 and seed 3,
// twinned with several seeds. One run of the same parameters with another seed fails most
// metrics (the pile of ~730 grains is chaotic); the replicates' spread beside the measurement
// uncertainty makes that comparison pass, says where the rig cannot resolve a tolerance, and
// still fails a real parameter error (mu_r 0.005) on the height, far beyond the spread.
// mu_s 0.6 against 0.3 is inside the scatter of this rig (measured, docs/twin.md).
// Replicates per twin: the default, 8 (CTest); GRAINTWIN_TEST_REPLICATES=N for another count
// (scripts/replicates-full.sh: 16).
#include <catch2/catch.hpp>

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "graintwin/core/units.h"
#include "graintwin/twin/synthetic.h"
#include "graintwin/twin/twin_run.h"

using namespace graintwin;
namespace fs = std::filesystem;

namespace {

const std::string kSource = GRAINTWIN_SOURCE_DIR;

size_t replicates() {
  const char* env = std::getenv("GRAINTWIN_TEST_REPLICATES");
  return env ? static_cast<size_t>(std::max(2, std::atoi(env))) : twin::kDefaultReplicates;
}

fs::path scratch() {
  static const fs::path dir =
      fs::temp_directory_path() / ("graintwin-test-replicates-" + std::to_string(::getpid()));
  return dir;
}

// The recording: the small rig as bundled, mu_s 0.3, seed 3, made once per process.
const fs::path& recording() {
  static const fs::path dir = [] {
    const fs::path d = scratch() / "mu_s-0.3-seed-3";
    fs::remove_all(d);
    twin::SyntheticOptions o;
    o.rig = kSource + "/datasets/rigs/slump-small.toml";
    o.material = kSource + "/datasets/materials/washed-coal-dry.toml";
    o.overrides = {"mu_s=0.3"};
    o.seed = 3;
    o.threads = 1;
    o.output = d.string();
    o.command_line = "test_twin_replicates";
    twin::makeSyntheticSlump(o);
    return d;
  }();
  return dir;
}

// The recording twinned with seeds 5, 6, ... (the recording's own material, mu_s 0.3, unless
// overridden), the replicates side by side on the cores.
twin::TwinResult twinOf(const std::string& out, std::vector<std::string> overrides) {
  twin::TwinOptions t;
  t.experiment = recording().string();
  t.output = (scratch() / out).string();
  overrides.push_back("run.seed=5");
  t.overrides = overrides;
  t.rigs_dir = kSource + "/datasets/rigs";
  t.replicates = replicates();
  t.figure_frames = 2;
  const auto r = twin::runTwin(t);
  for (const auto& m : r.comparison.metrics) {
    if (!m.replicates) continue;
    const auto& s = m.replicates->spread;
    std::printf(
        "  %-8s %-28s d %8.3f  s %7.3f  u_c %7.3f  k %5.2f  first seed alone %8.3f %s"
        "  [%s]\n",
        out.c_str(), m.key.c_str(), m.value * m.scale, s.spread * m.scale,
        s.combined_uncertainty * m.scale, s.coverage_factor, m.replicates->values[0] * m.scale,
        m.unit.c_str(), compare::verdictName(m.verdict));
  }
  std::printf("  %s: %zu replicates, %.1f s wall (simulation %.1f s)\n", out.c_str(),
              r.seeds.size(), r.wall_time, r.simulation_wall_time);
  return r;
}

const compare::Metric& metric(const compare::Comparison& c, const std::string& key) {
  for (const auto& m : c.metrics)
    if (m.key == key) return m;
  FAIL("no metric " << key);
  throw;
}

bool beyondSpread(const compare::Metric& m) {
  return m.replicates && std::abs(m.value) > m.replicates->spread.expanded_uncertainty() &&
         m.tolerance && std::abs(m.value) > *m.tolerance;
}

const char* kPileKeys[] = {"angle_left_difference_deg", "angle_right_difference_deg",
                           "pile_height_error_rel"};

}  // namespace

TEST_CASE("the same parameters with other seeds pass once the spread is stated",
          "[twin][replicates][slow]") {
  const auto r = twinOf("same", {});
  const auto& c = r.comparison;
  const size_t n = replicates();
  CHECK(c.replicates == n);
  CHECK(r.seeds.front() == 5);
  CHECK(r.seeds.back() == 5 + n - 1);
  CHECK(c.passed());
  size_t alone_fails = 0;  // the case: one run, seed 5, against the tolerances
  for (const auto& m : c.metrics) {
    INFO(m.key);
    REQUIRE(m.replicates);
    CHECK(m.replicates->values.size() == n);
    CHECK(m.verdict == compare::Verdict::pass);
    if (m.tolerance && std::abs(m.replicates->values[0]) > *m.tolerance) ++alone_fails;
  }
  CHECK(alone_fails >= 1);
  // The spread is stated, and it is real: flanks scatter by more than a degree, the height by
  // more than a per cent (measured over 8 seeds: 2.1 / 1.8 deg, 3.8 %).
  for (const char* key : kPileKeys) {
    INFO(key);
    const auto& s = metric(c, key).replicates->spread;
    CHECK(s.spread > (std::string(key).find("angle") == 0 ? 0.5 * units::deg : 0.01));
    CHECK(s.combined_uncertainty > s.spread);
  }
  // metrics.json and the report carry it.
  std::ifstream in(r.metrics_json);
  const auto j = nlohmann::json::parse(in);
  CHECK(j["simulation_replicates"] == n);
  CHECK(j["metrics"]["angle_left_difference_deg"]["replicates"]["values"].size() == n);
  CHECK(j["simulation"]["parameters"]["seeds"].get<std::string>().rfind("5, 6", 0) == 0);
  std::ifstream html_in(r.report_html);
  const std::string html((std::istreambuf_iterator<char>(html_in)),
                         std::istreambuf_iterator<char>());
  CHECK(html.find("class='band'") != std::string::npos);
  CHECK(html.find("simulation spread s") != std::string::npos);
}

TEST_CASE("mu_s 0.6 against a mu_s 0.3 recording: inside the small rig's scatter, and said so",
          "[twin][replicates][slow]") {
  const auto r = twinOf("mu_s_0.6", {"mu_s=0.6"});
  const auto& c = r.comparison;
  // Measured over 8 seeds each: the flanks and the height move by less than their spread
  // (docs/twin.md); the comparison does not claim a difference it cannot see ...
  for (const char* key : kPileKeys) {
    INFO(key);
    CHECK_FALSE(beyondSpread(metric(c, key)));
  }
  // ... and says that the 2 deg flank tolerance is inside this rig's scatter.
  bool said = false;
  for (const auto& w : c.warnings)
    said |= w.find("angle_") == 0 && w.find("cannot resolve") != std::string::npos;
  CHECK(said);
}

TEST_CASE("a real parameter error fails beyond the spread: mu_r 0.005 against 0.1",
          "[twin][replicates][slow]") {
  const auto r = twinOf("mu_r_low", {"mu_r=0.005"});
  // The pile is far lower (one seed: -26 to -35 %, test_twin_slump.cpp) than the height's
  // spread (~4 %) allows.
  const auto& height = metric(r.comparison, "pile_height_error_rel");
  CHECK(height.value < -0.15);
  CHECK(beyondSpread(height));
  CHECK(height.verdict == compare::Verdict::fail);
  CHECK_FALSE(r.comparison.passed());
}
