#include "graintwin/sim/rigs/incline_rig.h"

#include <numbers>

namespace graintwin::sim::rigs {

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = std::numbers::pi / 180.0;

void readTilt(const ConfigTable& t, InclineRigDef& r) {
  r.plane = t.choice("material", "boundary", {"particle", "boundary"}) == "particle"
                ? SurfaceKind::particle
                : SurfaceKind::boundary;
  r.max_angle = t.number("max_angle_deg", r.max_angle / kDeg, Range::leftOpen(0, 85)) * kDeg;
  r.start_angle = t.number("start_angle_deg", 0.0, Range::rightOpen(0, 85)) * kDeg;
  if (r.start_angle >= r.max_angle) t.fail("start_angle_deg", "must be below max_angle_deg");
  r.tilt_rate = t.number("rate_deg_s", r.tilt_rate / kDeg, Range::leftOpen(0, 90)) * kDeg;
  r.settle_time = t.number("settle_time_s", r.settle_time, Range::nonNegative());
  r.slip_distance = t.number("slip_distance_mm", r.slip_distance / kMm, Range::positive()) * kMm;
  r.sample_interval = t.number("sample_interval_s", r.sample_interval, Range::positive());
}

}  // namespace

InclineRigDef readInclineRig(const ConfigTable& root) {
  InclineRigDef r;
  r.source = root.file();
  const ConfigTable rig = root.table("rig");
  rig.choice("type", {"incline"});
  r.name = rig.string("name");
  const ConfigTable particle = root.table("particle");
  r.particle = readParticlePick(particle, true, true);
  if (const auto o = particle.optionalTable("orientation")) r.orientation = readOrientation(*o);
  readTilt(root.table("plane"), r);
  RigRunDef run;
  run.expected_impact_speed = 0.1;  // the particle rests: only the settling contact
  r.run = readRigRun(root.table("run"), run);
  return r;
}

}  // namespace graintwin::sim::rigs
