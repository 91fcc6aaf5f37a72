#include "graintwin/sim/rigs/hopper_rig.h"

#include <algorithm>
#include <numbers>

namespace graintwin::sim::rigs {

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = std::numbers::pi / 180.0;

// A length in mm: required when `required`, else with the field's current value as default.
double lengthMm(const ConfigTable& t, const char* key, bool required, double current, Range range) {
  return (required ? t.number(key, range) : t.number(key, current / kMm, range)) * kMm;
}

void readHopper(const ConfigTable& t, HopperRigDef& r) {
  r.shape = t.choice("shape", "cylindrical", {"cylindrical", "rectangular"}) == "rectangular"
                ? HopperShape::rectangular
                : HopperShape::cylindrical;
  const bool cyl = r.shape == HopperShape::cylindrical;
  r.inner_diameter = lengthMm(t, "inner_diameter_mm", cyl, r.inner_diameter, Range::positive());
  r.width = lengthMm(t, "width_mm", !cyl, r.width, Range::positive());
  r.depth = lengthMm(t, "depth_mm", !cyl, r.depth, Range::positive());
  r.wall_height = t.number("wall_height_mm", Range::positive()) * kMm;
  r.opening_diameter = t.number("opening_diameter_mm", Range::positive()) * kMm;
}

void readGate(const ConfigTable& t, HopperRigDef& r) {
  r.gate = t.choice("type", {"slide", "swing"}) == "swing" ? GateKind::swing : GateKind::slide;
  r.gate_clearance = t.number("clearance_mm", r.gate_clearance / kMm, Range::nonNegative()) * kMm;
  r.slide_speed = t.number("slide_speed_m_s", r.slide_speed, Range::positive());
  r.slide_travel = t.number("slide_travel_mm", 0.0, Range::nonNegative()) * kMm;
  r.swing_speed = t.number("swing_speed_deg_s", r.swing_speed / kDeg, Range::positive()) * kDeg;
  r.swing_angle = t.number("swing_angle_deg", r.swing_angle / kDeg, Range::leftOpen(0, 180)) * kDeg;
}

void readPlatform(const ConfigTable& t, HopperRigDef& r) {
  r.drop_height = t.number("drop_height_mm", Range::positive()) * kMm;
  r.platform_diameter = t.number("diameter_mm", Range::positive()) * kMm;
  r.sampling_rate = t.number("sampling_rate_hz", r.sampling_rate, Range::closed(10, 1e6));
  r.catch_depth = lengthMm(t, "catch_depth_mm", false, r.catch_depth, Range::positive());
  r.catch_diameter = lengthMm(t, "catch_diameter_mm", false, r.catch_diameter, Range::positive());
}

void readFill(const ConfigTable& t, HopperRigDef& r) {
  r.fill_height = t.number("height_mm", Range::positive()) * kMm;
  r.packing_fraction = t.number("packing_fraction", 0.0, Range::rightOpen(0, 0.74));
  r.pour_rate = t.number("pour_rate_per_s", r.pour_rate, Range::positive());
  r.pour_region_height =
      lengthMm(t, "pour_region_height_mm", false, r.pour_region_height, Range::positive());
  r.pour_speed = t.number("pour_speed_m_s", r.pour_speed, Range::nonNegative());
  r.fill_time_limit = t.number("time_limit_s", r.fill_time_limit, Range::positive());
}

void readRun(const ConfigTable& t, HopperRigDef& r) {
  r.dt = t.number("dt_s", 0.0, Range::nonNegative());
  r.rayleigh_fraction = t.number("rayleigh_fraction", r.rayleigh_fraction, Range::leftOpen(0, 1));
  r.collision_steps = t.number("collision_steps", r.collision_steps, Range::closed(10, 1e6));
  r.expected_impact_speed =
      t.number("expected_impact_speed_m_s", r.expected_impact_speed, Range::positive());
  r.neighbor_skin = lengthMm(t, "neighbor_skin_mm", false, 0.0, Range::nonNegative());
  r.rest_speed = lengthMm(t, "rest_speed_mm_s", false, r.rest_speed, Range::positive());
  r.flow_stop_time = t.number("flow_stop_time_s", r.flow_stop_time, Range::positive());
  r.discharge_time_limit = t.number("time_limit_s", r.discharge_time_limit, Range::positive());
  r.seed = static_cast<std::uint64_t>(t.integer("seed", 1, Range::nonNegative()));
  r.threads = static_cast<int>(t.integer("threads", 0, Range::closed(0, 1024)));
  r.snapshot_interval = t.number("snapshot_interval_s", r.snapshot_interval, Range::nonNegative());
  if (r.flow_stop_time >= r.discharge_time_limit)
    t.fail("flow_stop_time_s", "must be below time_limit_s");
}

void readMeasure(const ConfigTable& t, HopperRigDef& r) {
  r.baseline_time = t.number("baseline_s", r.baseline_time, Range::positive());
  r.flow_fit_low = t.number("flow_fit_low_fraction", r.flow_fit_low, Range::open(0, 1));
  r.flow_fit_high = t.number("flow_fit_high_fraction", r.flow_fit_high, Range::open(0, 1));
  if (r.flow_fit_low >= r.flow_fit_high)
    t.fail("flow_fit_high_fraction", "must exceed flow_fit_low_fraction");
  r.settle_window = t.number("settle_window_s", r.settle_window, Range::positive());
  r.median_window =
      static_cast<int>(t.integer("median_window", r.median_window, Range::closed(1, 1001)));
  if (r.median_window % 2 == 0) t.fail("median_window", "expected an odd number of samples");
  r.profile_grid = lengthMm(t, "profile_grid_mm", false, r.profile_grid, Range::positive());
  r.window.low = t.number("flank_low_fraction", r.window.low, Range::rightOpen(0, 1));
  r.window.high = t.number("flank_high_fraction", r.window.high, Range::leftOpen(0, 1));
  if (r.window.low >= r.window.high)
    t.fail("flank_high_fraction", "must exceed flank_low_fraction");
  r.radial_sectors =
      static_cast<int>(t.integer("radial_sectors", r.radial_sectors, Range::closed(1, 360)));
}

// Relations between fields that each look valid alone.
void checkGeometry(const ConfigTable& root, const HopperRigDef& r) {
  const ConfigTable hopper = root.table("hopper");
  const char* size_key = r.shape == HopperShape::cylindrical ? "inner_diameter_mm" : "width_mm";
  if (r.shape == HopperShape::rectangular && r.depth <= r.opening_diameter)
    hopper.fail("depth_mm", "the hopper must be wider than its opening (opening_diameter_mm)");
  if (2 * r.innerHalfWidth() <= r.opening_diameter)
    hopper.fail(size_key, "the hopper must be wider than its opening (opening_diameter_mm)");
  if (r.fill_height >= r.wall_height)
    root.table("fill").fail("height_mm", "the fill must be below the walls' top (wall_height_mm)");
  if (r.fill_height + r.pour_region_height > r.wall_height + 1e-12)
    root.table("fill").fail("pour_region_height_mm",
                            "the pour region must fit between the fill height and the walls' top");
  const ConfigTable platform = root.table("platform");
  if (r.platform_diameter <= r.opening_diameter)
    platform.fail("diameter_mm", "the platform must be wider than the opening");
  if (r.catch_diameter <= r.platform_diameter)
    platform.fail("catch_diameter_mm", "the catch floor must be wider than the platform");
  if (r.gate == GateKind::slide && r.slide_travel > 0 && r.slide_travel < r.opening_diameter)
    root.table("gate").fail("slide_travel_mm",
                            "the gate must travel at least the opening's "
                            "diameter to open it fully");
}

}  // namespace

double HopperRigDef::innerHalfWidth() const {
  return shape == HopperShape::cylindrical ? 0.5 * inner_diameter : 0.5 * std::min(width, depth);
}

HopperRigDef readHopperRig(const ConfigTable& root) {
  HopperRigDef r;
  r.source = root.file();
  const ConfigTable rig = root.table("rig");
  rig.choice("type", {"hopper"});
  r.name = rig.string("name");
  readHopper(root.table("hopper"), r);
  readGate(root.table("gate"), r);
  readPlatform(root.table("platform"), r);
  readFill(root.table("fill"), r);
  readRun(root.table("run"), r);
  if (const auto measure = root.optionalTable("measure")) readMeasure(*measure, r);
  checkGeometry(root, r);
  return r;
}

}  // namespace graintwin::sim::rigs
