#include "graintwin/sim/rigs/slump_rig.h"

#include <numbers>

namespace graintwin::sim::rigs {

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = std::numbers::pi / 180.0;

void readTube(const ConfigTable& t, SlumpRigDef& r) {
  r.tube_inner_diameter = t.number("inner_diameter_mm", Range::positive()) * kMm;
  r.tube_length = t.number("length_mm", Range::positive()) * kMm;
  r.tube_gap = t.number("gap_mm", 0.0, Range::nonNegative()) * kMm;
  r.tube_facets = static_cast<int>(t.integer("facets", r.tube_facets, Range::closed(8, 4096)));
  if (r.tube_facets % 4 != 0)
    t.fail("facets", "must be a multiple of 4 (the split plane runs through vertices)");
}

void readFill(const ConfigTable& t, SlumpRigDef& r) {
  r.fill_height = t.number("height_mm", Range::positive()) * kMm;
  r.packing_fraction = t.number("packing_fraction", 0.0, Range::rightOpen(0, 0.74));
  r.pour_rate = t.number("pour_rate_per_s", r.pour_rate, Range::positive());
  r.pour_region_height =
      t.number("pour_region_height_mm", r.pour_region_height / kMm, Range::positive()) * kMm;
  r.pour_speed = t.number("pour_speed_m_s", r.pour_speed, Range::nonNegative());
  r.fill_time_limit = t.number("time_limit_s", r.fill_time_limit, Range::positive());
}

void readRelease(const ConfigTable& t, SlumpRigDef& r) {
  r.release = t.choice("type", "swing_arm", {"swing_arm", "lift"}) == "lift"
                  ? ReleaseKind::lift
                  : ReleaseKind::swing_arm;
  r.pivot_height = t.number("pivot_height_mm", r.pivot_height / kMm, Range::positive()) * kMm;
  r.pivot_offset = t.number("pivot_offset_mm", 0.0, Range::nonNegative()) * kMm;
  r.swing_speed = t.number("swing_speed_deg_s", r.swing_speed / kDeg, Range::positive()) * kDeg;
  r.swing_angle = t.number("swing_angle_deg", r.swing_angle / kDeg, Range::leftOpen(0, 90)) * kDeg;
  r.lift_speed = t.number("lift_speed_mm_s", r.lift_speed / kMm, Range::positive()) * kMm;
  r.lift_distance = t.number("lift_distance_mm", r.lift_distance / kMm, Range::positive()) * kMm;
}

void readBase(const ConfigTable& t, SlumpRigDef& r) {
  r.base = t.choice("type", "granular", {"granular", "plate"}) == "plate" ? BaseKind::plate
                                                                          : BaseKind::granular;
  r.base_diameter = t.number("diameter_mm", Range::positive()) * kMm;
  r.catch_depth = t.number("catch_depth_mm", r.catch_depth / kMm, Range::positive()) * kMm;
  r.catch_diameter = t.number("catch_diameter_mm", r.catch_diameter / kMm, Range::positive()) * kMm;
}

void readRun(const ConfigTable& t, SlumpRigDef& r) {
  r.dt = t.number("dt_s", 0.0, Range::nonNegative());
  r.rayleigh_fraction = t.number("rayleigh_fraction", r.rayleigh_fraction, Range::leftOpen(0, 1));
  r.collision_steps = t.number("collision_steps", r.collision_steps, Range::closed(10, 1e6));
  r.expected_impact_speed =
      t.number("expected_impact_speed_m_s", r.expected_impact_speed, Range::positive());
  r.rest_speed = t.number("rest_speed_mm_s", r.rest_speed / kMm, Range::positive()) * kMm;
  r.slump_min_time = t.number("min_time_s", r.slump_min_time, Range::nonNegative());
  r.slump_time_limit = t.number("time_limit_s", r.slump_time_limit, Range::positive());
  r.seed = static_cast<std::uint64_t>(t.integer("seed", 1, Range::nonNegative()));
  r.threads = static_cast<int>(t.integer("threads", 0, Range::closed(0, 1024)));
  r.snapshot_interval = t.number("snapshot_interval_s", r.snapshot_interval, Range::nonNegative());
  if (r.slump_min_time >= r.slump_time_limit) t.fail("min_time_s", "must be below time_limit_s");
}

void readMeasure(const ConfigTable& t, SlumpRigDef& r) {
  r.profile_grid = t.number("profile_grid_mm", 1.0, Range::positive()) * kMm;
  r.window.low = t.number("flank_low_fraction", r.window.low, Range::rightOpen(0, 1));
  r.window.high = t.number("flank_high_fraction", r.window.high, Range::leftOpen(0, 1));
  if (r.window.low >= r.window.high)
    t.fail("flank_high_fraction", "must exceed flank_low_fraction");
  r.failed_fraction = t.number("column_failed_fraction", r.failed_fraction, Range::open(0, 1));
  r.radial_sectors =
      static_cast<int>(t.integer("radial_sectors", r.radial_sectors, Range::closed(1, 360)));
}

// Relations between fields that each look valid alone.
void checkGeometry(const ConfigTable& root, const SlumpRigDef& r) {
  if (r.fill_height >= r.tube_length)
    root.table("fill").fail("height_mm", "the fill must be below the tube's top (length_mm)");
  if (r.fill_height + r.pour_region_height > r.tube_length + 1e-12)
    root.table("fill").fail("pour_region_height_mm",
                            "the pour region must fit in the tube above the fill height");
  if (r.base_diameter <= r.tube_inner_diameter)
    root.table("base").fail("diameter_mm", "the base must be wider than the tube's I.D.");
  if (r.catch_diameter <= r.base_diameter)
    root.table("base").fail("catch_diameter_mm", "the catch floor must be wider than the base");
  if (r.release == ReleaseKind::swing_arm && r.pivot_height <= r.tube_length)
    root.table("release").fail("pivot_height_mm",
                               "the pivots must be above the tube's top (tube.length_mm)");
  if (r.pivot_offset >= 0.5 * r.tube_inner_diameter)
    root.table("release").fail(
        "pivot_offset_mm",
        "must be below the tube's inner radius (else the half swings into the fill)");
}

}  // namespace

SlumpRigDef readSlumpRig(const ConfigTable& root) {
  SlumpRigDef r;
  r.source = root.file();
  const ConfigTable rig = root.table("rig");
  rig.choice("type", {"slump"});
  r.name = rig.string("name");
  readTube(root.table("tube"), r);
  readFill(root.table("fill"), r);
  readRelease(root.table("release"), r);
  readBase(root.table("base"), r);
  readRun(root.table("run"), r);
  if (const auto measure = root.optionalTable("measure")) readMeasure(*measure, r);
  checkGeometry(root, r);
  return r;
}

}  // namespace graintwin::sim::rigs
