#include "graintwin/sim/rigs/drop_rig.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kMm = 1e-3;

SurfaceKind readSurface(const ConfigTable& t, const char* key) {
  return t.choice(key, "particle", {"particle", "boundary"}) == "boundary" ? SurfaceKind::boundary
                                                                           : SurfaceKind::particle;
}

void readDrop(const ConfigTable& t, DropRigDef& r) {
  r.height = t.number("height_mm", Range::positive()) * kMm;
  r.start_gap = t.number("start_gap_mm", r.start_gap / kMm, Range::positive()) * kMm;
  if (r.start_gap > r.height) t.fail("start_gap_mm", "must not exceed height_mm");
  r.plate = readSurface(t, "plate");
  r.vertical = t.choice("measure", "speed", {"speed", "vertical"}) == "vertical";
  r.rebound_time_limit = t.number("rebound_time_limit_s", r.rebound_time_limit, Range::positive());
}

void readSearch(const ConfigTable& t, DropRigDef& r) {
  r.target_restitution = t.number("target_restitution", 0.0, Range::rightOpen(0, 1));
  r.search_low = t.number("low", r.search_low, Range::open(0, 1));
  r.search_high = t.number("high", r.search_high, Range::leftOpen(0, 1));
  if (r.search_low >= r.search_high) t.fail("high", "must exceed low");
  r.search_tolerance = t.number("tolerance", r.search_tolerance, Range::open(0, 0.1));
  r.search_max_evaluations = static_cast<int>(
      t.integer("max_evaluations", r.search_max_evaluations, Range::closed(3, 200)));
}

}  // namespace

DropRigDef readDropRig(const ConfigTable& root) {
  DropRigDef r;
  r.source = root.file();
  const ConfigTable rig = root.table("rig");
  rig.choice("type", {"drop"});
  r.name = rig.string("name");
  r.particle = readParticlePick(root.table("particle"), false, false);
  for (const ConfigTable& o : root.tables("orientation"))
    r.orientations.push_back(readOrientation(o));
  if (r.orientations.empty()) r.orientations.push_back({});
  readDrop(root.table("drop"), r);
  RigRunDef run;
  run.collision_steps = 150;  // the CoR of a sphere within 0.5 % (tests/sim/test_restitution)
  run.rayleigh_fraction = 0.2;
  r.run = readRigRun(root.table("run"), run, false);
  if (const auto search = root.optionalTable("search")) readSearch(*search, r);
  return r;
}

}  // namespace graintwin::sim::rigs
