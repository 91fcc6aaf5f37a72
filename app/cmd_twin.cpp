// `graintwin twin EXPERIMENT_DIR_OR_RECORD [--material M] -o REPORT_DIR` (docs/twin.md): the
// recording measured by vision, the same rig simulated, both compared; a folder of recordings
// gives one report per recording and REPORT_DIR/index.html. `graintwin make-synthetic`: a
// synthetic slump recording made by the simulator and the renderer.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "graintwin/compare/report_html.h"
#include "graintwin/core/error.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/twin/experiment_source.h"
#include "graintwin/twin/rig_selection.h"
#include "graintwin/twin/synthetic.h"
#include "graintwin/twin/twin_run.h"
#include "number_check.h"
#include "output_directory.h"
#include "twin_progress.h"

namespace graintwin::app {

namespace {

namespace fs = std::filesystem;

// Warnings known before a run, on stderr as the rig runs print theirs.
void printWarning(const std::string& warning) {
  std::cerr << "warning: " << warning << "\n";
}

// The recordings of a folder that is not itself a recording: sub-folders with manifest.toml
// and .h5 records, in name order.
std::vector<std::string> recordingsIn(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(folder))
    if (twin::isExperiment(entry.path().string())) out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

void printResult(const twin::TwinResult& r) {
  const auto& c = r.comparison;
  std::cout << c.title << "\n";
  for (const auto& m : c.metrics) {
    std::cout << "  " << m.key << " = " << m.value * m.scale << " " << m.unit;
    if (m.replicates)
      std::cout << "  (spread " << m.replicates->spread.spread * m.scale << " " << m.unit
                << " over " << m.replicates->spread.replicates << " seeds, u_c "
                << m.replicates->spread.combined_uncertainty * m.scale << " " << m.unit << ")";
    std::cout << "  [" << compare::verdictName(m.verdict) << "]\n";
  }
  for (const auto& m : c.vision_error)
    std::cout << "  vision error " << m.key << " = " << m.value * m.scale << " " << m.unit << "\n";
  for (const auto& w : c.warnings) std::cout << "  warning: " << w << "\n";
  for (const auto& p : r.predictions)
    std::cout << "  predicted " << twin::predictionText(p) << "\n";
  std::cout << "report: " << r.report_html << "\nmetrics: " << r.metrics_json
            << "\nwall time: " << r.wall_time << " s (simulation " << r.simulation_wall_time
            << " s, " << r.seeds.size() << " replicate" << (r.seeds.size() == 1 ? "" : "s")
            << ")\n";
}

// The report folder of a recording in a folder of recordings.
std::string reportFolderOf(const twin::TwinOptions& base, const std::string& recording) {
  return (fs::path(base.output) / fs::path(recording).stem()).string();
}

void runFolder(const twin::TwinOptions& base, const std::vector<std::string>& recordings,
               const PhaseProgressPrinter& printer) {
  // No earlier report may stand beside this run's until it writes its own.
  for (const auto& rec : recordings) removeEarlierRunMarkers(reportFolderOf(base, rec));
  std::vector<compare::ReportEntry> entries;
  int failed = 0;
  for (const auto& rec : recordings) {
    twin::TwinOptions o = base;
    o.experiment = rec;
    const std::string name = fs::path(rec).stem().string();
    o.output = reportFolderOf(base, rec);
    std::cerr << "twin: " << rec << " -> " << o.output << "\n";
    try {
      const twin::TwinResult r = twin::runTwin(o);
      printer.end();
      printResult(r);
      entries.push_back(compare::reportEntry(r.comparison, name + "/report.html"));
    } catch (const InputError& e) {
      printer.end();
      ++failed;
      std::cerr << "error: " << rec << ": " << e.what() << "\n";
    }
  }
  createOutputDirectory(base.output);
  const std::string index = (fs::path(base.output) / "index.html").string();
  compare::writeIndex(entries, "graintwin twin: " + base.experiment, index);
  std::cout << "index: " << index << " (" << entries.size() << " reports, " << failed
            << " recordings refused)\n";
  if (failed)
    GT_INPUT_ERROR((InputLocation{base.experiment, 0, 0, ""}),
                   std::to_string(failed) + " of " + std::to_string(recordings.size()) +
                       " recordings could not be twinned (see above)");
}

void runTwinCommand(twin::TwinOptions o) {
  const OutputFolderLock lock = lockOutputFolder(o.output);  // one run per folder
  removeEarlierRunMarkers(o.output);
  const PhaseProgressPrinter printer =
      phaseProgressPrinter(std::cerr, ::isatty(STDERR_FILENO) == 1, "twin");
  o.progress = printer.progress;
  o.warn = printWarning;
  if (fs::is_directory(o.experiment) && !twin::isExperiment(o.experiment)) {
    const auto recordings = recordingsIn(o.experiment);
    if (recordings.empty())
      GT_INPUT_ERROR((InputLocation{o.experiment, 0, 0, ""}),
                     "neither a recording (no manifest.toml) nor a folder of recordings");
    runFolder(o, recordings, printer);
    return;
  }
  const twin::TwinResult r = twin::runTwin(o);
  printer.end();
  printResult(r);
}

// The camera options of make-synthetic (docs/twin.md): finite and in ranges the renderer and
// the recording's readers can work with. The base is drawn 30 px above the bottom of the frame.
void checkSyntheticCamera(const twin::SyntheticCamera& c) {
  requireNumber(c.width, "--width", Range::closed(16, 16384), "px");
  requireNumber(c.height, "--height", Range::closed(32, 16384),
                "px; the base is drawn 30 px above the bottom");
  // The run keeps a state for every frame: at 1000 fps a few thousand over a slump's seconds.
  requireNumber(c.fps, "--fps", Range::leftOpen(0, 1000), "frames per second");
  requireNumber(
      c.mm_per_px, "--mm-per-px", Range::closed(10.0 / c.width, 1e4 / c.width),
      "mm per px: the " + std::to_string(c.width) + " px wide frame 10 mm to 10 m across");
  // An angle of view of at most 90 degrees: the camera, at focal x scale from the pile axis,
  // stands outside the field it sees.
  requireNumber(c.focal_px, "--focal-px", Range::closed(0.5 * std::max(c.width, c.height), 1e6),
                "px: from half the larger side of the " + std::to_string(c.width) + " x " +
                    std::to_string(c.height) + " px frame, a 90 degree view");
  requireNumber(c.noise_sigma, "--noise", Range::closed(0, 1),
                "sensor noise sigma, a fraction of full scale: 0.01 is 2.55 grey levels");
}

}  // namespace

void addTwinCommands(CLI::App& app) {
  auto o = std::make_shared<twin::TwinOptions>();
  auto* t = app.add_subcommand(
      "twin",
      "Recording in, report out: vision on the frames, the same rig simulated, compared "
      "(REPORT_DIR/report.html, metrics.json, figures/)");
  t->add_option("EXPERIMENT_DIR_OR_RECORD", o->experiment,
                "experiment folder (manifest.toml), .h5 record, or a folder of recordings")
      ->required();
  t->add_option("--material", o->material,
                "material description (default: the manifest's material.material_file)")
      ->check(CLI::ExistingFile);
  t->add_option("--set", o->overrides, "override a rig or material key (key=value, repeatable)");
  t->add_option("--tolerances", o->tolerances, "TOML file with a [tolerances] table")
      ->check(CLI::ExistingFile);
  t->add_option("--rig", o->rig, "rig description (default: chosen for the manifest)")
      ->check(CLI::ExistingFile);
  o->rigs_dir = twin::bundledRigsDir();
  t->add_option("--rigs-dir", o->rigs_dir,
                "where rig descriptions are looked up; default (as resolved here, after '='): "
                "PREFIX/" +
                    std::string(twin::kInstalledRigsDir) +
                    " of an installed PREFIX/bin/graintwin, else the source tree's datasets/rigs")
      ->capture_default_str();
  t->add_option("--threads", o->threads, "OpenMP threads (0: all; default: the rig's)")
      ->check(CLI::Range(0, 1024));
  t->add_option("--replicates", o->replicates,
                "simulation runs with seeds seed, seed + 1, ...: each metric gets their spread "
                "beside the measurement uncertainty (1: one run, no spread)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  t->add_option("--replicate-jobs", o->replicate_jobs,
                "replicates run at once, each on its share of the threads (0: one per core)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  t->add_option("--figures", o->figure_frames, "photo / rendering pairs in the report")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  t->add_option("--predict-rpm", o->predict_rpm,
                "drum: also predict the dynamic angle at these speeds (rpm, repeatable)")
      ->check(CLI::Range(1e-3, 600.0));
  t->add_option("--posterior", o->posterior,
                "drum: calibration.json whose posterior gives the predictions' uncertainty")
      ->check(CLI::ExistingFile);
  t->add_option("-o,--output", o->output, "REPORT_DIR")->required();
  t->callback([o] { runTwinCommand(*o); });

  auto s = std::make_shared<twin::SyntheticOptions>();
  auto* m = app.add_subcommand(
      "make-synthetic",
      "A synthetic recording: run a slump rig and render its frames through a side camera, or run "
      "a hopper rig and log its platform force as a load cell (tare, noise); writes an experiment "
      "folder (manifest, frames or loadcell.csv, rig and material as run, truth.json, README)");
  m->add_option("RIG", s->rig, "rig description (datasets/rigs/*.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  m->add_option("--material", s->material, "material description")
      ->required()
      ->check(CLI::ExistingFile);
  m->add_option("--set", s->overrides, "override a rig or material key (key=value)");
  m->add_option("--seed", s->seed, "run.seed of the rig")->capture_default_str();
  m->add_option("--threads", s->threads, "OpenMP threads (0: all; default: the rig's)")
      ->check(CLI::Range(0, 1024));
  m->add_option("--id", s->id, "experiment id (default: <rig>-synthetic-<seed>)");
  m->add_option("--fps", s->camera.fps, "frame rate, in (0, 1000]")->capture_default_str();
  m->add_option("--mm-per-px", s->camera.mm_per_px,
                "scale at the pile axis (the frame 10 mm to 10 m across)")
      ->capture_default_str();
  m->add_option("--width", s->camera.width, "frame width in px, 16 to 16384")
      ->capture_default_str();
  m->add_option("--height", s->camera.height, "frame height in px, 32 to 16384")
      ->capture_default_str();
  m->add_option("--focal-px", s->camera.focal_px,
                "pinhole focal length, half the larger frame side to 1e6 (distance = focal x "
                "scale)")
      ->capture_default_str();
  m->add_option("--noise", s->camera.noise_sigma,
                "sensor noise sigma (fraction of full scale, 0 to 1)")
      ->capture_default_str();
  m->add_option("-o,--output", s->output, "experiment folder to write")->required();
  m->callback([s] {
    twin::SyntheticOptions opts = *s;
    checkSyntheticCamera(opts.camera);
    // One make-synthetic per target (replaced as a whole): the lock file lies beside it.
    const OutputFolderLock lock = lockOutputTarget(opts.output, "-o");
    const PhaseProgressPrinter printer =
        phaseProgressPrinter(std::cerr, ::isatty(STDERR_FILENO) == 1, "make-synthetic");
    opts.progress = printer.progress;
    opts.warn = printWarning;
    opts.command_line = "graintwin make-synthetic " + opts.rig + " --material " + opts.material;
    for (const auto& ov : opts.overrides) opts.command_line += " --set " + ov;
    const auto& c = opts.camera;
    std::ostringstream cmd;
    cmd << " --seed " << opts.seed << " --fps " << c.fps << " --mm-per-px " << c.mm_per_px
        << " --width " << c.width << " --height " << c.height << " --focal-px " << c.focal_px
        << " --noise " << c.noise_sigma << " -o " << opts.output;
    opts.command_line += cmd.str();
    const std::string type = sim::rigs::rigType(opts.rig);
    if (type != "slump" && type != "hopper")
      GT_INPUT_ERROR((InputLocation{opts.rig, 0, 0, "rig.type"}),
                     "make-synthetic makes slump or hopper recordings ([rig] type = \"slump\" or "
                     "\"hopper\"), not '" +
                         type + "'");
    if (type == "hopper") {
      const twin::SyntheticResult r = twin::makeSyntheticHopper(opts);
      printer.end();
      std::cout << "wrote " << opts.output << ": loadcell.csv with " << r.load_cell_rows
                << " rows, simulated " << r.simulated_time << " s in " << r.wall_time << " s\n";
      return;
    }
    const twin::SyntheticResult r = twin::makeSyntheticSlump(opts);
    printer.end();
    std::cout << "wrote " << opts.output << ": " << r.frames << " frames (release frame "
              << r.release_frame << "), " << r.png_bytes / 1024 << " KiB of PNG, simulated "
              << r.simulated_time << " s in " << r.wall_time << " s\n";
  });
}

}  // namespace graintwin::app
