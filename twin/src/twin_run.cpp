#include "graintwin/twin/twin_run.h"

#include <chrono>
#include <filesystem>

#include <opencv2/core.hpp>

#include "graintwin/compare/metrics_json.h"
#include "graintwin/compare/replicate_comparison.h"
#include "graintwin/compare/report_html.h"
#include "graintwin/compare/tolerances.h"
#include "graintwin/core/error.h"
#include "graintwin/core/number_text.h"
#include "graintwin/twin/drum_twin.h"
#include "graintwin/twin/hopper_twin.h"
#include "graintwin/twin/pile_vision.h"
#include "graintwin/twin/render_view.h"
#include "graintwin/twin/rig_selection.h"
#include "graintwin/twin/side_observables.h"
#include "graintwin/vision/image_io.h"
#include "replicate_runs.h"
#include "twin_steps.h"

namespace graintwin::twin {

namespace fs = std::filesystem;

using namespace detail;

namespace {

// Up to `n` frame indices from the release frame to the last frame, evenly spread, the last
// frame always included.
std::vector<int> figureFrames(int release, int last, size_t n) {
  std::vector<int> out;
  const int span = last - release;
  if (n <= 1 || span <= 0) return {last};
  const size_t count = std::min<size_t>(n, static_cast<size_t>(span) + 1);
  for (size_t k = 0; k < count; ++k) {
    const int idx = release + static_cast<int>(std::lround(double(span) * k / (count - 1)));
    if (out.empty() || idx != out.back()) out.push_back(idx);
  }
  return out;
}

// A hopper recording: the load cell's discharge observables against the simulated platform's.
TwinResult runHopperTwin(const TwinOptions& o, const ExperimentSource& e) {
  const auto t0 = std::chrono::steady_clock::now();
  RigSelection rig;
  const std::vector<std::string> overrides = rigOverrides(o, e, rig);
  HopperInputs in = sim::rigs::loadRigInputs<sim::rigs::HopperRigDef>(
      rig.rig_file, materialFor(o.material, e.record.manifest, e.folder), overrides,
      sim::rigs::readHopperRig);
  const compare::CompareSettings settings = compareSettings(o, e);
  compare::Observables exp = experimentHopperObservables(e);
  const std::vector<std::string> early = warningsBeforeRun(e, in.sources.warnings, o.warn);
  TwinResult result;
  result.seeds = detail::replicateSeeds(in.rig.seed, o.replicates);
  const size_t jobs = detail::replicateJobs(o.replicates, o.replicate_jobs, o.threads);
  std::vector<HopperRun> runs(o.replicates);
  std::vector<compare::Observables> sims(o.replicates);
  const auto t_sim = std::chrono::steady_clock::now();
  detail::forEachReplicate(o.replicates, jobs, [&](size_t k) {
    HopperInputs ink = in;
    ink.rig.seed = result.seeds[k];
    ink.rig.threads = detail::threadsPerReplicate(in.rig.threads, o.threads, jobs);
    runs[k] = runHopperRig(ink, detail::replicateProgress(o.progress, k, o.replicates, jobs));
    sims[k] = simulationHopperObservables(runs[k], ink, rig.reason);
  });
  result.simulation_wall_time = secondsSince(t_sim);
  addReplicateProvenance(sims[0].provenance, result.seeds, jobs);
  result.comparison = compare::compareReplicates(exp, sims, settings);
  result.comparison.warnings.insert(result.comparison.warnings.begin(), early.begin(), early.end());
  for (size_t k = 0; k < runs.size(); ++k)
    addReplicateWarnings(result.comparison.warnings, runs[k].outcome.warnings, result.seeds[k],
                         runs.size());
  writeOutputs(o.output, result);
  result.wall_time = secondsSince(t0);
  return result;
}

struct Figure {
  int frame = 0;      // experiment frame index
  double tau = 0;     // s after the release
  cv::Mat photo;      // experiment frame
  cv::Mat rendering;  // simulation rendered at tau
};

cv::Mat sideBySide(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat out;
  cv::hconcat(a, b, out);
  return out;
}

std::string frameTag(int k) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02d", k);
  return buf;
}

}  // namespace

std::string materialFor(const std::string& material, const ingest::ExperimentManifest& m,
                        const std::string& folder) {
  if (!material.empty()) return material;
  if (m.material.material_file.empty())
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "material.material_file"}),
                   "no material description: give --material MATERIAL.toml or "
                   "material.material_file in the manifest");
  const fs::path p = fs::path(folder) / m.material.material_file;
  if (!fs::is_regular_file(p))
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "material.material_file"}),
                   "no such file: " + p.string());
  return p.string();
}

namespace {

// One simulation replicate of a slump twin: the run, its final state through the camera and
// the vision pipeline, its two sides (rendered + vision, particles).
struct SlumpReplicate {
  SlumpCapture capture;
  cv::Mat final_image;  // the rendered final state
  compare::Observables rendered, particles;
};

// The shared inputs of a slump twin's replicates.
struct SlumpTwinInputs {
  const ExperimentSource& experiment;
  const sim::rigs::SlumpInputs& inputs;
  const vision::RenderCamera& camera;
  const vision::PileImageOptions& vision_options;
  std::string rig_reason;
};

SlumpReplicate runSlumpReplicate(const SlumpTwinInputs& t, const sim::rigs::SlumpInputs& in,
                                 const std::vector<double>& taus, const RunProgress& progress) {
  SlumpReplicate r;
  r.capture = runSlumpCapture(in, taus, progress);
  const ExperimentSource& e = t.experiment;
  const vision::Walls walls =
      slumpBaseWalls(in.rig.base_diameter, -sim::rigs::meanRadius(in.material.size));
  const cv::Mat sim_background = e.background.empty()
                                     ? cv::Mat()
                                     : renderSpheres(r.capture.final_state, walls, t.camera, true);
  r.final_image = renderSpheres(r.capture.final_state, walls, t.camera, false);
  const vision::PileImageResult pile =
      measurePile(r.final_image, sim_background, e.camera, t.vision_options,
                  "rendered simulation (final state)");
  const double px_per_m = e.camera.mapping.pxPerMetreAt({0, 0});
  r.rendered = renderedObservables(pile, px_per_m, r.capture.outcome, in);
  r.rendered.label = "simulation";
  r.rendered.provenance.parameters.push_back({"rig chosen by", t.rig_reason});
  r.particles = simulationObservables(r.capture.outcome, in);
  r.particles.label = "simulation (particles)";
  return r;
}

// The replicates of a slump twin, `jobs` at a time; replicate 0 keeps the states at `taus`.
std::vector<SlumpReplicate> runSlumpReplicates(const TwinOptions& o, const SlumpTwinInputs& t,
                                               const std::vector<std::uint64_t>& seeds,
                                               const std::vector<double>& taus, size_t jobs) {
  std::vector<SlumpReplicate> out(seeds.size());
  detail::forEachReplicate(seeds.size(), jobs, [&](size_t k) {
    sim::rigs::SlumpInputs in = t.inputs;
    in.rig.seed = seeds[k];
    in.rig.threads = detail::threadsPerReplicate(t.inputs.rig.threads, o.threads, jobs);
    out[k] = runSlumpReplicate(t, in, k == 0 ? taus : std::vector<double>{},
                               detail::replicateProgress(o.progress, k, seeds.size(), jobs));
  });
  return out;
}

}  // namespace

TwinResult runTwin(const TwinOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.replicates < 1)
    GT_INPUT_ERROR((InputLocation{"--replicates", 0, 0, ""}), "at least 1 replicate");
  TwinResult result;
  // Everything that can be refused is read before the simulation starts.
  const ExperimentSource e = openExperiment(o.experiment);
  if (e.record.manifest.rig.type == ingest::RigType::hopper) return runHopperTwin(o, e);
  if (e.record.manifest.rig.type == ingest::RigType::rotating_drum) return runDrumTwin(o, e);
  if (!o.predict_rpm.empty() || !o.posterior.empty())
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "--predict-rpm"}),
                   "predictions at other speeds are for drum recordings only");
  RigSelection rig;
  const std::vector<std::string> overrides = rigOverrides(o, e, rig);
  sim::rigs::SlumpInputs in = sim::rigs::loadSlumpInputs(
      rig.rig_file, materialFor(o.material, e.record.manifest, e.folder), overrides);
  compare::CompareSettings settings = compareSettings(o, e);
  const vision::RenderCamera camera =
      renderCameraFor(e.camera, e.record.manifest.camera, e.record.manifest.source);
  const std::vector<std::string> early = warningsBeforeRun(e, in.warnings, o.warn);

  // 1. The recording: release frame, the pile in the last frame.
  const ReleaseFrame release = findReleaseFrame(e);
  const int last = static_cast<int>(e.frameCount()) - 1;
  const vision::PileImageOptions vopt =
      pileOptions(!e.background.empty(), in.rig.window, in.rig.profile_grid);
  const vision::PileImageResult exp_pile =
      measurePile(e.frame(last), e.background, e.camera, vopt, e.frameName(last));

  // 2. The simulation replicates, the first keeping the states at the figure frames' times
  // after the release; 3. each through the camera and the same vision pipeline.
  std::vector<Figure> figs;
  std::vector<double> taus;
  for (int idx : figureFrames(release.frame, last, std::max<size_t>(1, o.figure_frames))) {
    figs.push_back({idx, e.frameTime(size_t(idx)) - release.time, e.frame(idx), {}});
    taus.push_back(figs.back().tau);
  }
  result.seeds = detail::replicateSeeds(in.rig.seed, o.replicates);
  const size_t jobs = detail::replicateJobs(o.replicates, o.replicate_jobs, o.threads);
  const auto t_sim = std::chrono::steady_clock::now();
  std::vector<SlumpReplicate> reps =
      runSlumpReplicates(o, {e, in, camera, vopt, rig.reason}, result.seeds, taus, jobs);
  result.simulation_wall_time = secondsSince(t_sim);
  const SlumpReplicate& first = reps[0];
  const vision::Walls walls =
      slumpBaseWalls(in.rig.base_diameter, -sim::rigs::meanRadius(in.material.size));
  for (size_t k = 0; k < figs.size(); ++k)
    figs[k].rendering = figs[k].frame == last
                            ? first.final_image
                            : renderSpheres(first.capture.frames[k], walls, camera, false);

  // 4. Compare and write. The recording is compared with the simulation measured the same way
  // (rendered through its camera, the same vision pipeline), so the method's own bias cancels;
  // the rendered measurement against the particles is the vision method's error (of the first
  // replicate).
  compare::Observables exp = experimentObservables(e, exp_pile, in);
  std::vector<compare::Observables> sims;
  for (const SlumpReplicate& r : reps) sims.push_back(r.rendered);
  addReplicateProvenance(sims[0].provenance, result.seeds, jobs);
  const Segmentation rendered = renderedSegmentation(e);
  for (compare::Observables& s : sims) {
    s.provenance.segmentation = rendered.method;
    s.provenance.segmentation_reason = rendered.reason;
  }
  exp.images.release_time = release.time;
  for (const auto& f : figs) {
    exp.images.frames.push_back(
        {e.frameTime(size_t(f.frame)), encodePng(f.photo), "", e.frameName(f.frame)});
    sims[0].images.frames.push_back(
        {f.tau, encodePng(f.rendering), "", "rendered, t = " + numberText(f.tau, 4) + " s"});
    settings.image_times.push_back(f.tau);
  }
  result.comparison = compare::compareReplicates(exp, sims, settings);
  // rendered + vision (sim) against the particles: compare's metrics of that pair.
  result.comparison.vision_error =
      compare::compareObservables(first.particles, first.rendered, settings).metrics;
  result.comparison.simulation_rendered = first.particles;
  result.comparison.warnings.insert(result.comparison.warnings.begin(), early.begin(), early.end());
  for (size_t k = 0; k < reps.size(); ++k)
    addReplicateWarnings(result.comparison.warnings, reps[k].capture.outcome.warnings,
                         result.seeds[k], reps.size());

  fs::create_directories(fs::path(o.output) / "figures");
  for (size_t k = 0; k < figs.size(); ++k) {
    const std::string path = (fs::path(o.output) / "figures" / ("pair_" + frameTag(k) + ".png"));
    vision::writeImageAtomically(path, sideBySide(figs[k].photo, figs[k].rendering));
    result.figures.push_back(path);
  }
  writeOutputs(o.output, result);
  result.wall_time = secondsSince(t0);
  return result;
}

}  // namespace graintwin::twin
