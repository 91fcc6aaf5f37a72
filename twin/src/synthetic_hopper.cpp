// graintwin make-synthetic for a hopper rig: the platform force of a simulated discharge written
// as a load cell would log it (synthetic.h).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/core/number_text.h"
#include "graintwin/core/utc_time.h"
#include "graintwin/ingest/experiment.h"
#include "graintwin/sim/rigs/hopper_report.h"
#include "graintwin/twin/hopper_twin.h"
#include "graintwin/twin/synthetic.h"
#include "synthetic_files.h"

#ifndef GRAINTWIN_VERSION
#define GRAINTWIN_VERSION "unknown"
#endif

namespace graintwin::twin {

namespace fs = std::filesystem;

namespace {

// The logger's CSV: the platform empty (force 0) from `pre_gate` before the gate opening, then
// the simulated force, each reading plus the tare and Gaussian noise; the logger's clock reads
// `clock_offset` at the gate opening.
std::string loadCellCsv(const TimeSeries& force, const HopperLog& log, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, log.noise_sigma);
  const double dt = force.time.size() > 1 ? force.time[1] - force.time[0] : 1e-3;
  std::ostringstream s;
  s << "time (s),force (N)\n";
  s.precision(9);
  auto row = [&](double t, double f) {
    s << t + log.clock_offset << "," << f + log.tare + noise(rng) << "\n";
  };
  const double first = force.time.empty() ? 0 : force.time.front();
  const long before = static_cast<long>(std::floor((log.pre_gate + first) / dt));
  for (long k = before; k >= 1; --k) row(first - k * dt, 0.0);
  for (size_t i = 0; i < force.time.size(); ++i) row(force.time[i], force.value[i]);
  return s.str();
}

std::string hopperManifest(const SyntheticOptions& o, const HopperInputs& in, const HopperRun& run,
                           const HopperLog& log) {
  const auto& r = in.rig;
  std::ostringstream s;
  s << "# SYNTHETIC: made by graintwin make-synthetic (simulator), not measured.\n"
    << "# rig.toml and material.toml are the descriptions as run; README.md says how.\n"
    << "schema_version = 1\n\n[experiment]\n"
    << "id = \"" << (o.id.empty() ? r.name + "-synthetic-" + std::to_string(o.seed) : o.id)
    << "\"\ndate = \"" << utcTimestampNow().substr(0, 10) << "\"\n"
    << "operator = \"graintwin make-synthetic (synthetic)\"\n"
    << "notes = \"Synthetic load-cell log: the simulator's " << r.name
    << " platform force with tare and noise, run.seed = " << o.seed << "\"\n\n"
    << "[rig]\ntype = \"hopper\"\nname = \"" << r.name << "\"\n\n[rig.hopper]\n";
  if (r.shape == sim::rigs::HopperShape::cylindrical)
    s << "inner_diameter_mm = " << numberText(r.inner_diameter * 1e3, 10) << "\n";
  else
    s << "inner_width_mm = " << numberText(r.width * 1e3, 10) << "\n";
  s << "opening_diameter_mm = " << numberText(r.opening_diameter * 1e3, 10) << "\n\n"
    << "[rig.platform]\ndrop_height_mm = " << numberText(r.drop_height * 1e3, 10) << "\n\n"
    << "[rig.fill]\nheight_mm = " << numberText(r.fill_height * 1e3, 10)
    << "\nmass_kg = " << numberText(run.outcome.mass.filled_kg, 6) << "\n\n[material]\n"
    << "name = \"" << in.material.particle.name << "\"\nmaterial_file = \"material.toml\"\n\n"
    << "[load_cell]\nsampling_rate_hz = 0   # the median logged interval\n\n"
    << "[files]\nload_cell_csv = \"loadcell.csv\"\n\n[events]\ngate_open_time_s = "
    << numberText(log.clock_offset, 10) << "\n\n[analysis]\nmedian_window = " << r.median_window
    << "\nflow_fit_window = [" << numberText(r.flow_fit_low, 6) << ", "
    << numberText(r.flow_fit_high, 6) << "]\nsettle_window_s = " << numberText(r.settle_window, 6)
    << "\n";
  return s.str();
}

std::string hopperReadme(const SyntheticOptions& o, const HopperInputs& in, const HopperRun& run,
                         const HopperLog& log, size_t rows) {
  std::ostringstream s;
  s << "# " << fs::path(o.output).filename().string() << ": a synthetic hopper recording\n\n"
    << "**Synthetic, not measured.** Made by `graintwin make-synthetic` (graintwin "
    << GRAINTWIN_VERSION << "): the simulator ran the hopper rig `rig.toml` with the material "
    << "`material.toml` (both as run, overrides applied); `loadcell.csv` is the platform's "
    << "normal force as a load cell logs it.\n\n    " << o.command_line << "\n\n"
    << "| what | value |\n| --- | --- |\n"
    << "| rig | " << in.rig.name << " (from " << in.sources.rig_path << ") |\n"
    << "| material | " << in.material.particle.name << " (from " << in.sources.material_path
    << ") |\n";
  for (const auto& ov : in.sources.overrides) s << "| override | `" << ov << "` |\n";
  s << warningRows(in.sources.warnings) << "| run.seed | " << o.seed << " |\n"
    << "| grains | " << run.outcome.mass.filled << " (" << numberText(run.outcome.mass.filled_kg, 4)
    << " kg) |\n"
    << "| load cell | " << numberText(in.rig.sampling_rate, 6) << " Hz, " << rows
    << " rows; the platform empty for " << numberText(log.pre_gate, 3)
    << " s before the gate opens; tare " << numberText(log.tare, 4) << " N; Gaussian noise "
    << numberText(log.noise_sigma, 4) << " N (seeded); the logger's clock reads "
    << numberText(log.clock_offset, 4) << " s at the gate opening (events.gate_open_time_s) |\n\n"
    << "Each sample is the mean platform force over its interval. `truth.json` holds the rig's "
    << "own analysis of the noise-free force (the force itself is in loadcell.csv). No camera "
       "frames (a load-cell recording).\n\n"
    << "Twin it (docs/twin.md):\n\n    graintwin twin " << o.output << " -o out/twin-report\n";
  return s.str();
}

}  // namespace

SyntheticResult makeSyntheticHopper(const SyntheticOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> overrides = o.overrides;
  overrides.push_back("run.seed=" + std::to_string(o.seed));
  HopperInputs in = sim::rigs::loadRigInputs<sim::rigs::HopperRigDef>(o.rig, o.material, overrides,
                                                                      sim::rigs::readHopperRig);
  if (o.threads >= 0) in.rig.threads = o.threads;
  RecordingFolder folder(o.output);  // refuses a target it would not replace, before the run
  tellInputWarnings(o.warn, in.sources.warnings);
  const HopperRun run = runHopperRig(in, o.progress);
  const fs::path out = folder.path();
  const std::string csv = loadCellCsv(run.outcome.force_time, o.load_cell, o.seed);
  writeFileAtomically((out / "loadcell.csv").string(), csv);
  writeFileAtomically((out / "manifest.toml").string(), hopperManifest(o, in, run, o.load_cell));
  writeFileAtomically((out / "rig.toml").string(),
                      resolvedToml(o.rig, in.sources.overrides, "rig:"));
  writeFileAtomically((out / "material.toml").string(),
                      resolvedToml(o.material, in.sources.overrides, "material:"));
  nlohmann::json truth = sim::rigs::hopperObservablesJson(run.outcome, run.scene);
  truth.erase("force_time");  // loadcell.csv holds it (with tare and noise)
  addInputWarnings(truth, in.sources.warnings);
  truth["synthetic"] = true;
  truth["note"] = "the rig's own measurements of the run that made this recording";
  writeFileAtomically((out / "truth.json").string(), truth.dump(2) + "\n");
  SyntheticResult res;
  res.load_cell_rows = static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  res.simulated_time = run.outcome.end_time;
  res.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFileAtomically((out / "README.md").string(),
                      hopperReadme(o, in, run, o.load_cell, res.load_cell_rows));
  folder.commit();
  return res;
}

}  // namespace graintwin::twin
