// Filling a side from JSON (observables.md keys in mm/deg) and from core's discharge analysis;
// pairing images by the release frame.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "graintwin/compare/image_pairing.h"
#include "graintwin/compare/observables_io.h"
#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "platform_signal.h"

using namespace graintwin;
using namespace graintwin::compare;

TEST_CASE("pile observables from summary.json keys in mm and deg", "[compare][io]") {
  const auto j = nlohmann::json::parse(R"({
    "pile_height_mm": 48.5, "base_diameter_mm": 170, "angle_left_deg": 31.5,
    "angle_right_deg": null, "flank_fits": {"left": {"angle_stderr_deg": 0.25}},
    "bulk_density_kg_m3": 1510, "bulk_density_uncertainty_kg_m3": 12, "column_failed": true,
    "profile": {"x_mm": [-1, 0, 1], "h_mm": [0, 2, 0]}})");
  const PileData d = pileDataFromJson(j, "summary.json");
  CHECK(d.pile_height->value == Approx(0.0485));
  CHECK_FALSE(d.pile_height->uncertainty);
  CHECK(d.base_diameter->value == Approx(0.170));
  CHECK(d.angle_left->value == Approx(31.5 * units::deg));
  CHECK(*d.angle_left->uncertainty == Approx(0.25 * units::deg));
  CHECK_FALSE(d.angle_right);  // null: no valid fit
  CHECK(*d.bulk_density->uncertainty == 12);
  CHECK(*d.column_failed);
  REQUIRE(d.profile);
  CHECK(d.profile->h[1] == Approx(0.002));
  CHECK(d.profile->x[0] == Approx(-0.001));
}

TEST_CASE("hopper observables from JSON with the pile below", "[compare][io]") {
  const auto j = nlohmann::json::parse(R"({
    "force_time": {"time_s": [0, 0.1, 0.2], "value_N": [0, 1, 2]},
    "arrival_time_s": 0.2, "arrival_time_uncertainty_s": 0.001, "discharged_mass_kg": 1.0,
    "discharge_time_s": 1.8, "mass_flow_rate_kg_s": 0.5, "drained_angle_deg": 38,
    "drained_angle_stderr_deg": 0.5, "drop_height_mm": 200, "force_noise_sigma_N": 0.02,
    "pile_below": {"pile_height_mm": 30}})");
  const HopperData d = hopperDataFromJson(j, "hopper.json");
  REQUIRE(d.force_time);
  CHECK(d.force_time->value[2] == 2);
  CHECK(*d.arrival_time->uncertainty == 0.001);
  CHECK(d.drained_angle->value == Approx(38 * units::deg));
  CHECK(*d.drained_angle->uncertainty == Approx(0.5 * units::deg));
  CHECK(*d.drop_height == Approx(0.2));
  CHECK(*d.force_noise_sigma == 0.02);
  CHECK(d.pile_below->pile_height->value == Approx(0.03));
}

TEST_CASE("JSON of the wrong type is refused with the file and key", "[compare][io]") {
  auto keyOf = [](const char* text) {
    try {
      hopperDataFromJson(nlohmann::json::parse(text), "bad.json");
    } catch (const InputError& e) {
      CHECK(e.location().file == "bad.json");
      return e.location().key;
    }
    return std::string("no error");
  };
  CHECK(keyOf(R"({"arrival_time_s": "0.2"})") == "arrival_time_s");
  CHECK(keyOf(R"({"force_time": {"time_s": [0, 1], "value_N": [0]}})") == "force_time");
  CHECK(keyOf(R"({"force_time": {"time_s": [0, "x"], "value_N": [0, 1]}})") ==
        "force_time.time_s[1]");
  CHECK(keyOf(R"({"pile_below": {"column_failed": 1}})") == "pile_below.column_failed");
  CHECK(keyOf(R"({"pile_below": {"profile": {"x_mm": [0]}}})") == "pile_below.profile.h_mm");
  CHECK(keyOf(R"([1, 2])") == "(root)");
}

TEST_CASE("hopper observables from core's discharge analysis", "[compare][io]") {
  test::Platform rig;  // 0.5 kg/s, 1 kg, 0.2 m drop
  rig.noise = 0.01;
  rig.gate = 0.5;
  signals::DischargeSettings s;
  s.gate_open_time = 0.5;
  const signals::DischargeResult r = signals::analyseDischarge(rig.signal(0, 4, 1e-3, 4), s);
  const HopperData d = hopperDataFromDischarge(r);
  REQUIRE(d.arrival_time);
  CHECK(d.arrival_time->value == Approx(rig.fallTime()).margin(1e-3));
  CHECK(d.discharged_mass->value == Approx(1.0).epsilon(0.01));
  CHECK(d.mass_flow_rate->value == Approx(0.5).epsilon(0.02));
  CHECK(*d.discharge_time->uncertainty == Approx(std::sqrt(2.0) * 1e-3));
  CHECK(d.force_time->time.front() == Approx(-0.5));  // t = 0 at the gate
  // Without the gate the arrival is not measured, so it is left out.
  const HopperData no_gate =
      hopperDataFromDischarge(signals::analyseDischarge(rig.signal(0, 4, 1e-3, 4), {}));
  CHECK_FALSE(no_gate.arrival_time);
}

TEST_CASE("images are paired by the time after each side's release frame", "[compare][io]") {
  ImageSequence e, s;
  e.release_time = 2.0;  // the experiment's camera clock
  for (double t : {1.9, 2.0, 2.5, 3.0, 3.5}) e.frames.push_back({t, "", "e.png", ""});
  for (double t : {0.0, 0.4, 1.1, 1.5}) s.frames.push_back({t, "", "s.png", ""});  // from release
  const auto pairs = pairImages(e, s, {0.5, 1.0});
  REQUIRE(pairs.size() == 2);
  CHECK(pairs[0].experiment.time == Approx(0.5));
  CHECK(pairs[0].simulation.time == Approx(0.4));
  CHECK(pairs[0].mismatch == Approx(0.1));
  CHECK(pairs[1].simulation.time == Approx(1.1));
  const auto spread = pairImages(e, s, {}, 3);  // first, middle, last experiment frames
  REQUIRE(spread.size() == 3);
  CHECK(spread[0].time == Approx(-0.1));
  CHECK(spread[1].time == Approx(0.5));
  CHECK(spread[2].time == Approx(1.5));
  CHECK(spread[2].simulation.time == Approx(1.5));
  CHECK(pairImages(e, ImageSequence{}, {}).empty());
}
