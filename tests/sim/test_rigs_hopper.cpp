// A small flat-bottomed hopper (about 900 spheres, 30 mm opening, 100 mm drop): every grain is
// accounted for (in the hopper, on the platform, lost, in flight) in exact counts, the platform
// force at rest equals the weight of the grains on it within 1 %, the first arrival comes a
// free-fall time after the gate uncovers the opening, and the observables of the force signal
// agree with the particles' own record. The bundled description loads and sizes a ~20,000-sphere
// fill; bad descriptions fail with file, line and key.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>

#include "graintwin/sim/rigs/hopper_box_mesh.h"
#include "graintwin/sim/rigs/hopper_run.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/sim/simulation.h"
#include "rig_file_edit.h"

using namespace graintwin;
using namespace graintwin::sim;
using namespace graintwin::sim::rigs;
using namespace graintwin::test;

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;
const std::string kRoot = GRAINTWIN_SOURCE_DIR;
const std::string kHopper = kRoot + "/datasets/rigs/hopper-40mm.toml";
const std::string kDry = kRoot + "/datasets/materials/washed-coal-dry.toml";

MaterialSet coarseCoal() {
  MaterialSet m;
  m.particle = {"coal", 1e7, 0.35, 1430};
  m.reference_youngs_modulus = 1e7;
  m.loose_bulk_density = 800;
  m.fill_bulk_density = 800;
  m.boundary = {"perspex", 1e7, 0.37, 1190};
  m.particle_particle = {"coal", "coal", 0.6, 0.05, 0.55};
  m.particle_boundary = {"coal", "perspex", 0.43, 0.05, 0.6};
  m.size.kind = SizeDistributionDef::Kind::uniform;
  m.size.min_radius = 2.2e-3;
  m.size.max_radius = 2.8e-3;
  return m;
}

HopperRigDef smallHopper(GateKind gate) {
  HopperRigDef r;
  r.name = "small-hopper";
  r.inner_diameter = 0.06;
  r.wall_height = 0.08;
  r.opening_diameter = 0.03;
  r.gate = gate;
  r.slide_speed = 2.0;
  r.swing_speed = 2000 / kToDeg;
  r.swing_angle = 90 / kToDeg;
  r.drop_height = 0.1;
  r.platform_diameter = 0.2;
  r.catch_depth = 0.03;
  r.catch_diameter = 0.3;
  r.fill_height = 0.04;
  r.pour_region_height = 0.03;
  r.pour_rate = 20000;
  r.fill_time_limit = 0.8;
  r.flow_stop_time = 0.15;
  r.discharge_time_limit = 2.5;
  r.threads = 1;
  r.snapshot_interval = 0;
  r.settle_window = 0.05;
  // About 0.05 kg discharged: single impacts are a large part of the reading, so the signal is
  // smoothed over 41 ms before the crossings (the bundled rig discharges ~30 times more).
  r.median_window = 41;
  return r;
}

struct SmallRun {
  HopperRigDef rig;
  HopperScene scene;
  HopperOutcome outcome;
  std::unique_ptr<Simulation> final_state;
};

const SmallRun& smallRun(GateKind gate, HopperShape shape = HopperShape::cylindrical) {
  static std::map<std::pair<GateKind, HopperShape>, std::unique_ptr<SmallRun>> runs;
  auto& run = runs[{gate, shape}];
  if (!run) {
    run = std::make_unique<SmallRun>();
    run->rig = smallHopper(gate);
    if (shape == HopperShape::rectangular) {
      run->rig.shape = shape;
      run->rig.width = 0.056;
      run->rig.depth = 0.05;
      // Grains of 4.4-5.6 mm with mu_s 0.6 arch over the 30 mm opening (6 diameters) in some
      // realisations: seen with 72 of 948 grains out. 36 mm (7 diameters) flows.
      run->rig.opening_diameter = 0.036;
    }
    run->scene = buildHopperScene(run->rig, coarseCoal());
    run->outcome = runHopper(run->scene, run->rig, {}, &run->final_state);
    const HopperOutcome& o = run->outcome;
    std::printf(
        "small hopper (%s gate): %zu grains, gate at %.3f s, end %.3f s, %lld steps; "
        "hopper %zu, platform %zu, lost %zu, flight %zu; arrival %.4f s, discharged "
        "%.4f kg, discharge time %.3f s, flow %.4f kg/s, drained %.1f deg, pile %.1f deg\n",
        gate == GateKind::slide ? "slide" : "swing", o.mass.filled, o.gate_time, o.end_time,
        static_cast<long long>(o.steps), o.mass.in_hopper, o.mass.on_platform, o.mass.lost,
        o.mass.in_flight, o.discharge.arrival_time, o.discharge.discharged_mass,
        o.discharge.discharge_time, o.discharge.mass_flow_rate, o.drained.angle * kToDeg,
        o.pile_below.side.angle_of_repose * kToDeg);
  }
  return *run;
}

// Mean of the force samples in the last `window` seconds [N].
double finalForce(const TimeSeries& f, double window) {
  double sum = 0;
  int n = 0;
  for (size_t k = 0; k < f.size(); ++k)
    if (f.time[k] >= f.time.back() - window) {
      sum += f.value[k];
      ++n;
    }
  return sum / n;
}

}  // namespace

TEST_CASE("hopper: every grain is accounted for and the platform weighs the discharged mass",
          "[rigs][hopper]") {
  const SmallRun& r = smallRun(GateKind::slide);
  const HopperOutcome& o = r.outcome;
  size_t inserted = 0;
  for (const PourState& p : r.final_state->pourStates()) inserted += p.inserted;
  REQUIRE(inserted == r.scene.fill_count);
  CHECK(o.discharge_ended);
  const MassAccount& m = o.mass;
  CHECK(m.filled == r.scene.fill_count);
  CHECK(m.in_hopper + m.on_platform + m.lost + m.in_flight == m.filled);
  CHECK(m.in_flight == 0);
  CHECK(m.filled_kg == Approx(m.in_hopper_kg + m.on_platform_kg + m.lost_kg + m.in_flight_kg));
  // A real discharge that leaves a drained crater behind.
  CHECK(m.on_platform > m.filled / 2);
  CHECK(m.in_hopper > 0);
  const double g = norm(r.scene.def.gravity);
  const double weight = m.on_platform_kg * g;
  CHECK(finalForce(o.force_time, 0.05) == Approx(weight).epsilon(0.01));
  REQUIRE(o.discharge.mass_valid);
  CHECK(o.discharge.discharged_mass == Approx(m.on_platform_kg).epsilon(0.01));
}

TEST_CASE("hopper: the rectangular hopper's base covers the rectangle less the opening",
          "[rigs][hopper]") {
  const double w = 0.08, d = 0.05, r = 0.015;
  const TriangleMesh plate = makeHoledPlateMesh(w, d, r, 64);
  double area = 0;
  for (const auto& t : plate.triangles()) {
    const Vec3 a = plate.vertices()[t[0]], b = plate.vertices()[t[1]], c = plate.vertices()[t[2]];
    const Vec3 n = cross(b - a, c - a);
    CHECK(std::abs(n.x) + std::abs(n.y) < 1e-15);  // flat, in z = 0
    area += 0.5 * norm(n);
  }
  for (const Vec3& v : plate.vertices()) {
    CHECK(v.z == 0);
    CHECK(std::abs(v.x) <= 0.5 * w + 1e-15);
    CHECK(std::abs(v.y) <= 0.5 * d + 1e-15);
    CHECK(std::hypot(v.x, v.y) >= r * (1 - 1e-12));
  }
  // The hole is a polygon inscribed in the circle: at most 0.2 % of its area short with 64 rays.
  const double hole = std::numbers::pi * r * r;
  CHECK(area <= w * d - hole * (1 - 0.002));
  CHECK(area >= w * d - hole - 1e-15);
  const TriangleMesh box = makeHopperBoxMesh(w, d, 0.06, r, 64, 3);
  double walls = 0;
  for (const auto& t : box.triangles()) {
    const Vec3 a = box.vertices()[t[0]], b = box.vertices()[t[1]], c = box.vertices()[t[2]];
    walls += 0.5 * norm(cross(b - a, c - a));
  }
  CHECK(walls - area == Approx(2 * (w + d) * 0.06).epsilon(1e-12));
}

TEST_CASE("hopper: a rectangular hopper discharges with every grain accounted for",
          "[rigs][hopper]") {
  const SmallRun& r = smallRun(GateKind::slide, HopperShape::rectangular);
  const HopperOutcome& o = r.outcome;
  CHECK(o.discharge_ended);
  const MassAccount& m = o.mass;
  CHECK(m.filled == r.scene.fill_count);
  CHECK(m.in_hopper + m.on_platform + m.lost + m.in_flight == m.filled);
  CHECK(m.in_flight == 0);
  CHECK(m.on_platform > m.filled / 2);
  CHECK(m.in_hopper > 0);
  CHECK(finalForce(o.force_time, 0.05) ==
        Approx(m.on_platform_kg * norm(r.scene.def.gravity)).epsilon(0.01));
  CHECK(o.drained.left.valid);
  CHECK(o.drained.right.valid);
  CHECK(o.fill.density == Approx(800).epsilon(0.15));
}

TEST_CASE("hopper: the signal's discharge time and flow rate agree with each other",
          "[rigs][hopper]") {
  const SmallRun& r = smallRun(GateKind::slide);
  const HopperOutcome& o = r.outcome;
  const signals::DischargeResult& d = o.discharge;
  REQUIRE(d.discharge_time_valid);
  REQUIRE(d.flow_valid);
  CHECK(d.time_5 > d.arrival_time);
  CHECK(d.time_95 < o.last_exit_time + 0.2);
  // The signal during the flow is the weight on the platform plus the stream's impact, W t_f g
  // (discharge_analysis.h): it steps up by W t_f at the arrival and drops by it when the flow
  // stops. Here W t_f is ~25 % of the mass, above the 5 % mark, so the 5 % crossing is the
  // arrival and the 95 % one comes t_f before 95 % of the mass is down: T = 0.95 M / W - t_f.
  // (Without the impact term the mean rate 0.9 M / T would be ~30 % above the slope.) A small
  // fill's flow slows as the hopper empties, and single realisations of ~700 discharged grains
  // scatter: seen 3-20 % between the rate this predicts and the fitted slope.
  const double fall = r.rig.drop_height - r.rig.gate_clearance;
  const double t_f = std::sqrt(2 * fall / norm(r.scene.def.gravity));
  REQUIRE(d.mass_flow_rate * t_f > 0.05 * d.discharged_mass);
  const double predicted_rate = 0.95 * d.discharged_mass / (d.discharge_time + t_f);
  CHECK(d.mass_flow_rate == Approx(predicted_rate).epsilon(0.3));
  CHECK(d.flow_fit_start >= d.time_5 - 0.01);
  CHECK(d.flow_fit_end <= d.time_95 + 0.01);
  // Material left on the flat base slopes up to the wall; the pile below has flanks. The ledge
  // between the 30 mm opening and the 60 mm wall is 15 mm, three grains: one grain more or less
  // at its top moves the fitted slope by several degrees (seen 43-53 deg over realisations).
  CHECK(o.drained.left.valid);
  CHECK(o.drained.right.valid);
  CHECK(o.drained.angle * kToDeg > 10);
  CHECK(o.drained.angle * kToDeg < 65);
  // The pile below (a low heap of ~600 spheres on a 200 mm platform) is measured.
  CHECK(o.pile_below.side.pile_height > 0.005);
  CHECK(o.pile_below.side.base_diameter > r.rig.opening_diameter);
}

TEST_CASE("hopper: the first grains arrive a free-fall time after the gate uncovers the opening",
          "[rigs][hopper]") {
  for (GateKind gate : {GateKind::slide, GateKind::swing}) {
    const SmallRun& r = smallRun(gate);
    const HopperOutcome& o = r.outcome;
    REQUIRE(o.discharge.arrival_valid);
    // A grain resting on the gate falls from the gate's height to the platform.
    const double fall = r.rig.drop_height - r.rig.gate_clearance;
    const double t_f = std::sqrt(2 * fall / norm(r.scene.def.gravity));
    INFO("gate " << (gate == GateKind::slide ? "slide" : "swing") << ": arrival "
                 << o.discharge.arrival_time << " s, free fall " << t_f << " s, first gap "
                 << o.gate.first_gap << " s, fully open " << o.gate.fully_open << " s");
    // Up to 5 % early: with the run's reduced Young's modulus the column's contacts hold
    // overlaps of ~10 um that spring back when the gate goes, so the lowest grains leave the
    // outlet moving a few cm/s (seen: 3.5 % early for the slide, 4 % for the swing). Late by at
    // most the time to clear the opening and the onset detection's few samples.
    CHECK(o.discharge.arrival_time >= o.gate.first_gap + 0.95 * t_f);
    CHECK(o.discharge.arrival_time <= o.gate.fully_open + t_f + 0.01);
  }
}

TEST_CASE("hopper: the bundled description loads and sizes a ~20,000-sphere fill",
          "[rigs][hopper][config]") {
  const auto in = loadRigInputs(kHopper, kDry, {}, readHopperRig);
  CHECK(rigType(kHopper) == "hopper");
  CHECK(in.rig.opening_diameter == Approx(0.04));
  CHECK(in.rig.drop_height == Approx(0.2));
  CHECK(in.rig.sampling_rate == Approx(1000));
  CHECK(in.rig.gate == GateKind::slide);
  const HopperScene scene = buildHopperScene(in.rig, in.material);
  CHECK(scene.fill_count > 18000);
  CHECK(scene.fill_count < 22000);
  CHECK(scene.def.wall_record_interval == Approx(1e-3));
  // Overrides reach the rig file.
  const auto b =
      loadRigInputs(kHopper, kDry, {"fill_height_mm=100", "gate.type=swing"}, readHopperRig);
  CHECK(b.rig.fill_height == Approx(0.1));
  CHECK(b.rig.gate == GateKind::swing);
}

TEST_CASE("a hopper description with a missing or impossible field fails with file, line and key",
          "[rigs][hopper][config]") {
  checkFieldErrors(
      kHopper, "hopper.toml",
      [](const std::string& path) { loadRigInputs(path, kDry, {}, readHopperRig); },
      {
          {"^inner_diameter_mm", "", "hopper.inner_diameter_mm", "", "[hopper]"},
          {"^inner_diameter_mm", "inner_diameter_mm = 30", "hopper.inner_diameter_mm",
           "inner_diameter_mm", ""},
          {"^shape", "shape = \"conical\"", "hopper.shape", "shape", ""},
          {"^shape", "shape = \"rectangular\"", "hopper.width_mm", "", "[hopper]"},
          {"^opening_diameter_mm", "", "hopper.opening_diameter_mm", "", "[hopper]"},
          {"^opening_diameter_mm", "opening_diameter_mm = -40", "hopper.opening_diameter_mm",
           "opening_diameter_mm", ""},
          {"^wall_height_mm", "wall_height_mm = 150", "fill.pour_region_height_mm",
           "pour_region_height_mm", ""},
          {"^height_mm", "height_mm = 250", "fill.height_mm", "height_mm", ""},
          {"^height_mm", "", "fill.height_mm", "", "[fill]"},
          {"^type = \"slide\"", "type = \"trapdoor\"", "gate.type", "type = \"trapdoor\"", ""},
          {"^type = \"slide\"", "", "gate.type", "", "[gate]"},
          {"^slide_speed_m_s", "slide_speed_m_s = 0", "gate.slide_speed_m_s", "slide_speed_m_s",
           ""},
          {"^slide_travel_mm", "slide_travel_mm = 10", "gate.slide_travel_mm", "slide_travel_mm",
           ""},
          {"^swing_angle_deg", "swing_angle_deg = 200", "gate.swing_angle_deg", "swing_angle_deg",
           ""},
          {"^drop_height_mm", "", "platform.drop_height_mm", "", "[platform]"},
          {"^drop_height_mm", "drop_height_mm = 0", "platform.drop_height_mm", "drop_height_mm",
           ""},
          {"^diameter_mm", "diameter_mm = 30", "platform.diameter_mm", "diameter_mm", ""},
          {"^sampling_rate_hz", "sampling_rate_hz = 1", "platform.sampling_rate_hz",
           "sampling_rate_hz", ""},
          {"^catch_diameter_mm", "catch_diameter_mm = 300", "platform.catch_diameter_mm",
           "catch_diameter_mm", ""},
          {"^flow_stop_time_s", "flow_stop_time_s = 30", "run.flow_stop_time_s", "flow_stop_time_s",
           ""},
          {"^flow_fit_high_fraction", "flow_fit_high_fraction = 0.1",
           "measure.flow_fit_high_fraction", "flow_fit_high_fraction", ""},
          {"^median_window", "median_window = 20", "measure.median_window", "median_window", ""},
          {"^catch_depth_mm", "catch_depth_mm = 50\ncatch_dept_mm = 5", "platform.catch_dept_mm",
           "catch_dept_mm", ""},
      });
}
