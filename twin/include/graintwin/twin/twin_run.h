// `graintwin twin`: one recording in, one report out (docs/twin.md).
//  1. the recording (folder or record) is opened and its frames measured with vision: the
//     release frame, the pile at rest in the last frame;
//  2. the simulator's rig is chosen for the manifest (rig_selection.h) and run with the
//     material and the overrides, keeping the states at the figure frames' times, once per
//     replicate (seeds seed, seed + 1, ...; replicate 0 keeps the rig's seed);
//  3. the simulated pile is measured twice: from the particles (the rig's own measurement) and
//     rendered through the recording's camera and measured by the same vision pipeline (their
//     difference is the vision method's own error);
//  4. compare aligns, computes the metrics against the replicates' mean with their spread
//     (compare/replicate_comparison.h), judges them against the tolerances and writes
//     REPORT_DIR/report.html, REPORT_DIR/metrics.json; the figures (photo next to the rendered
//     simulation at matching times after the release) go to REPORT_DIR/figures/.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "graintwin/compare/comparison.h"
#include "graintwin/twin/drum_prediction.h"
#include "graintwin/twin/slump_capture.h"

namespace graintwin::twin {

// Eight replicates: with four, the standard deviation of a flank or the height is too uncertain
// (the case, seeds 5-8, gave the height s = 1.9 %; seeds 5-12: 3.8 %), and on two cores
// the bundled slump example stays well under a minute (docs/twin.md, "Replicates").
inline constexpr size_t kDefaultReplicates = 8;

struct TwinOptions {
  std::string experiment;                  // folder with manifest.toml, or an .h5 record
  std::string material;                    // material description; "" = the manifest's
                                           //   material.material_file (relative to the folder)
  std::vector<std::string> overrides;      // --set key=value, applied after the manifest's values
  std::string tolerances;                  // TOML with [tolerances]; "" = compare's defaults
  std::string rig;                         // --rig: rig description; "" = chosen (rig_selection.h)
  std::string rigs_dir;                    // where rig descriptions are looked up by name / type
  std::string output;                      // REPORT_DIR
  int threads = -1;                        // OpenMP threads of all replicates together (0: all
                                           //   cores); -1: the rig's, at most each replicate's
                                           //   share of the cores
  size_t replicates = kDefaultReplicates;  // simulation runs, seeds seed .. seed + N - 1 (>= 1)
  int replicate_jobs = 0;                  // replicates run at once; 0: one per core (up to N)
  size_t figure_frames = 4;                // photo / rendering pairs in the report (>= 1)
  std::vector<double> predict_rpm;         // drum only: 1/min, speeds to predict the dynamic
                                           //   angle at (drum_prediction.h)
  std::string posterior;                   // drum only: calibration.json for the predictions'
                                           //   uncertainty; "" = the runs' scatter only
  RunProgress progress;                    // progress of the simulation (may be empty)
  WarningSink warn;  // the warnings of the recording (a background not found, frames declared
                     //   missing) and of the rig's plausibility, before the simulation starts
                     //   (may be empty); metrics.json's warnings hold them too
};

struct TwinResult {
  compare::Comparison comparison;
  std::string report_html, metrics_json;    // paths written
  std::vector<std::string> figures;         // paths written
  double wall_time = 0;                     // s, the whole run
  double simulation_wall_time = 0;          // s, the rig runs (all replicates, measured)
  std::vector<std::uint64_t> seeds;         // the replicates' run.seed, in replicate order
  std::vector<DrumPrediction> predictions;  // drum: one per TwinOptions::predict_rpm
};

// Runs the pipeline and writes the outputs (each atomically; REPORT_DIR is created). Throws
// InputError for bad input (located), Error otherwise.
TwinResult runTwin(const TwinOptions& options);

// The material description for a recording: `material` when given, else the manifest's
// material.material_file resolved against the experiment folder. InputError when neither.
std::string materialFor(const std::string& material, const ingest::ExperimentManifest& manifest,
                        const std::string& folder);

}  // namespace graintwin::twin
