#include "graintwin/twin/twin_run.h"

#include <chrono>
#include <filesystem>

#include <opencv2/core.hpp>

#include "graintwin/compare/metrics_json.h"
#include "graintwin/compare/report_html.h"
#include "graintwin/compare/tolerances.h"
#include "graintwin/core/error.h"
#include "graintwin/twin/hopper_twin.h"
#include "graintwin/twin/pile_vision.h"
#include "graintwin/twin/render_view.h"
#include "graintwin/twin/rig_selection.h"
#include "graintwin/twin/side_observables.h"
#include "graintwin/vision/image_io.h"
#include "number_text.h"

namespace graintwin::twin {

namespace fs = std::filesystem;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

// The rig description for the recording and the overrides: the manifest's, then the user's.
std::vector<std::string> rigOverrides(const TwinOptions& o, const ExperimentSource& e,
                                      RigSelection& rig) {
  rig = selectRig(e.record.manifest, e.folder, o.rig,
                  o.rigs_dir.empty() ? bundledRigsDir() : o.rigs_dir);
  std::vector<std::string> overrides = rig.overrides;
  overrides.insert(overrides.end(), o.overrides.begin(), o.overrides.end());
  return overrides;
}

compare::CompareSettings compareSettings(const TwinOptions& o, const ExperimentSource& e) {
  compare::CompareSettings settings;
  if (!o.tolerances.empty()) settings.tolerances = compare::readTolerancesFile(o.tolerances);
  settings.title = e.record.manifest.id + ": " + ingest::rigTypeName(e.record.manifest.rig.type) +
                   " recording vs simulation";
  return settings;
}

void writeOutputs(const std::string& output, TwinResult& result) {
  fs::create_directories(output);
  result.metrics_json = (fs::path(output) / "metrics.json").string();
  result.report_html = (fs::path(output) / "report.html").string();
  compare::writeMetricsJson(result.comparison, result.metrics_json);
  compare::writeReport(result.comparison, result.report_html);
}

// A hopper recording: the load cell's discharge observables against the simulated platform's.
TwinResult runHopperTwin(const TwinOptions& o, const ExperimentSource& e) {
  const auto t0 = std::chrono::steady_clock::now();
  RigSelection rig;
  const std::vector<std::string> overrides = rigOverrides(o, e, rig);
  HopperInputs in = sim::rigs::loadRigInputs<sim::rigs::HopperRigDef>(
      rig.rig_file, materialFor(o.material, e.record.manifest, e.folder), overrides,
      sim::rigs::readHopperRig);
  if (o.threads >= 0) in.rig.threads = o.threads;
  const compare::CompareSettings settings = compareSettings(o, e);
  compare::Observables exp = experimentHopperObservables(e);
  TwinResult result;
  const auto t_sim = std::chrono::steady_clock::now();
  const HopperRun run = runHopperRig(in, o.progress);
  result.simulation_wall_time = secondsSince(t_sim);
  compare::Observables sim = simulationHopperObservables(run, in, rig.reason);
  result.comparison = compare::compareObservables(exp, sim, settings);
  result.comparison.warnings.insert(result.comparison.warnings.end(), run.outcome.warnings.begin(),
                                    run.outcome.warnings.end());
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

TwinResult runTwin(const TwinOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TwinResult result;
  // Everything that can be refused is read before the simulation starts.
  const ExperimentSource e = openExperiment(o.experiment);
  if (e.record.manifest.rig.type == ingest::RigType::hopper) return runHopperTwin(o, e);
  RigSelection rig;
  const std::vector<std::string> overrides = rigOverrides(o, e, rig);
  sim::rigs::SlumpInputs in = sim::rigs::loadSlumpInputs(
      rig.rig_file, materialFor(o.material, e.record.manifest, e.folder), overrides);
  if (o.threads >= 0) in.rig.threads = o.threads;
  compare::CompareSettings settings = compareSettings(o, e);
  const vision::RenderCamera camera =
      renderCameraFor(e.camera, e.record.manifest.camera, e.record.manifest.source);

  // 1. The recording: release frame, the pile in the last frame.
  const ReleaseFrame release = findReleaseFrame(e);
  const int last = static_cast<int>(e.frameCount()) - 1;
  const vision::PileImageOptions vopt =
      pileOptions(!e.background.empty(), in.rig.window, in.rig.profile_grid);
  const vision::PileImageResult exp_pile =
      measurePile(e.frame(last), e.background, e.camera, vopt, e.frameName(last));

  // 2. The simulation, keeping the states at the figure frames' times after the release.
  std::vector<Figure> figs;
  std::vector<double> taus;
  for (int idx : figureFrames(release.frame, last, std::max<size_t>(1, o.figure_frames))) {
    figs.push_back({idx, e.frameTime(size_t(idx)) - release.time, e.frame(idx), {}});
    taus.push_back(figs.back().tau);
  }
  const auto t_sim = std::chrono::steady_clock::now();
  const SlumpCapture cap = runSlumpCapture(in, taus, o.progress);
  result.simulation_wall_time = secondsSince(t_sim);

  // 3. The simulation through the camera and the same vision pipeline.
  const vision::Walls walls =
      slumpBaseWalls(in.rig.base_diameter, -sim::rigs::meanRadius(in.material.size));
  const cv::Mat sim_background =
      e.background.empty() ? cv::Mat() : renderSpheres(cap.final_state, walls, camera, true);
  const cv::Mat sim_final = renderSpheres(cap.final_state, walls, camera, false);
  const vision::PileImageResult sim_pile =
      measurePile(sim_final, sim_background, e.camera, vopt, "rendered simulation (final state)");
  for (size_t k = 0; k < figs.size(); ++k)
    figs[k].rendering =
        figs[k].frame == last ? sim_final : renderSpheres(cap.frames[k], walls, camera, false);

  // 4. Compare and write. The recording is compared with the simulation measured the same way
  // (rendered through its camera, the same vision pipeline), so the method's own bias cancels;
  // the rendered measurement against the particles is the vision method's error.
  const double px_per_m = e.camera.mapping.pxPerMetreAt({0, 0});
  compare::Observables exp = experimentObservables(e, exp_pile, in);
  compare::Observables particles = simulationObservables(cap.outcome, in);
  compare::Observables sim = renderedObservables(sim_pile, px_per_m, cap.outcome, in);
  sim.label = "simulation";
  sim.provenance.parameters.push_back({"rig chosen by", rig.reason});
  const Segmentation rendered = renderedSegmentation(e);
  sim.provenance.segmentation = rendered.method;
  sim.provenance.segmentation_reason = rendered.reason;
  particles.label = "simulation (particles)";
  exp.images.release_time = release.time;
  for (const auto& f : figs) {
    exp.images.frames.push_back(
        {e.frameTime(size_t(f.frame)), encodePng(f.photo), "", e.frameName(f.frame)});
    sim.images.frames.push_back(
        {f.tau, encodePng(f.rendering), "", "rendered, t = " + numberText(f.tau, 4) + " s"});
    settings.image_times.push_back(f.tau);
  }
  result.comparison = compare::compareObservables(exp, sim, settings);
  // rendered + vision (sim) against the particles: compare's metrics of that pair.
  result.comparison.vision_error = compare::compareObservables(particles, sim, settings).metrics;
  result.comparison.simulation_rendered = particles;
  result.comparison.warnings.insert(result.comparison.warnings.end(), cap.outcome.warnings.begin(),
                                    cap.outcome.warnings.end());
  result.comparison.warnings.insert(result.comparison.warnings.end(), e.warnings.begin(),
                                    e.warnings.end());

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
