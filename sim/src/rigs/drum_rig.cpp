#include "graintwin/sim/rigs/drum_rig.h"

#include <filesystem>

namespace graintwin::sim::rigs {

namespace {

constexpr double kMm = 1e-3;

void readDrum(const ConfigTable& t, DrumRigDef& r) {
  r.diameter = t.number("diameter_mm", Range::positive()) * kMm;
  r.depth = t.number("depth_mm", Range::positive()) * kMm;
  r.rpm = t.number("rpm", Range::open(0, 600));
  r.wall = t.choice("material", "boundary", {"particle", "boundary"}) == "particle"
               ? SurfaceKind::particle
               : SurfaceKind::boundary;
  const std::string wall = t.choice("wall", "analytic", {"analytic", "mesh"});
  // The mesh keys may stay in the file with the analytic wall (a switch of `wall` only).
  const std::string file = t.string("mesh_file", "");
  const double unit = t.choice("mesh_units", "mm", {"mm", "m"}) == "mm" ? 1e-3 : 1.0;
  if (wall != "mesh") return;
  if (file.empty()) t.fail("wall", "wall = \"mesh\" needs mesh_file");
  std::filesystem::path path(file);
  if (path.is_relative()) path = std::filesystem::path(t.file()).parent_path() / path;
  if (!std::filesystem::exists(path)) t.fail("mesh_file", "no such mesh file: " + path.string());
  r.mesh_file = path.string();
  r.mesh_unit = unit;
}

void readFill(const ConfigTable& t, DrumRigDef& r) {
  r.fill_fraction = t.number("fraction", Range::leftOpen(0, 0.65));
  r.packing_fraction = t.number("packing_fraction", 0.0, Range::rightOpen(0, 0.74));
  r.pour_rate = t.number("pour_rate_per_s", r.pour_rate, Range::positive());
  r.fill_settle_time = t.number("settle_time_s", r.fill_settle_time, Range::nonNegative());
  r.fill_time_limit = t.number("time_limit_s", r.fill_time_limit, Range::positive());
}

void readMeasure(const ConfigTable& t, DrumRigDef& r) {
  r.rotation_settle_time = t.number("settle_time_s", r.rotation_settle_time, Range::nonNegative());
  r.window = t.number("window_s", r.window, Range::positive());
  r.sample_interval = t.number("sample_interval_s", r.sample_interval, Range::positive());
  if (r.sample_interval > r.window) t.fail("sample_interval_s", "must not exceed window_s");
  r.chord_fraction = t.number("chord_fraction", r.chord_fraction, Range::leftOpen(0, 1));
  r.grid = t.number("grid_mm", r.grid / kMm, Range::positive()) * kMm;
  if (r.grid > 0.1 * r.diameter) t.fail("grid_mm", "must be below a tenth of the drum's diameter");
}

}  // namespace

DrumRigDef readDrumRig(const ConfigTable& root) {
  DrumRigDef r;
  r.source = root.file();
  const ConfigTable rig = root.table("rig");
  rig.choice("type", {"drum"});
  r.name = rig.string("name");
  readDrum(root.table("drum"), r);
  readFill(root.table("fill"), r);
  if (const auto measure = root.optionalTable("measure")) readMeasure(*measure, r);
  RigRunDef run;
  run.expected_impact_speed = 0.5;
  r.run = readRigRun(root.table("run"), run);
  return r;
}

}  // namespace graintwin::sim::rigs
