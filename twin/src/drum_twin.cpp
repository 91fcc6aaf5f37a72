#include "graintwin/twin/drum_twin.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "graintwin/compare/comparison.h"
#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "graintwin/core/number_text.h"
#include "graintwin/core/units.h"
#include "graintwin/sim/rigs/drum_run.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "graintwin/twin/drum_prediction.h"
#include "graintwin/twin/drum_view.h"
#include "graintwin/twin/side_observables.h"
#include "graintwin/vision/drum.h"
#include "graintwin/vision/image_io.h"
#include "replicate_runs.h"
#include "twin_steps.h"

namespace graintwin::twin {

namespace fs = std::filesystem;
using namespace detail;

namespace {

using DrumInputs = sim::rigs::RigInputs<sim::rigs::DrumRigDef>;

// The photo measured: the circle (camera.origin_px and the diameter at the camera's scale, else
// found by vision), its scale, the vision result and the pixel classes.
struct DrumPhoto {
  vision::DrumCircle circle;
  double px_per_m = 0;
  std::string scale_source;  // how px_per_m was found
  std::string circle_source;
  vision::DrumResult result;
  cv::Mat mask;  // drumPhaseMask
};

vision::DrumCircle drumCircle(const ExperimentSource& e, double px_per_m, std::string& source) {
  const ingest::ExperimentManifest& m = e.record.manifest;
  if (m.camera.origin_px && px_per_m > 0) {
    source = "camera.origin_px, drum.diameter_mm at the camera's scale";
    return {{(*m.camera.origin_px)[0], (*m.camera.origin_px)[1]},
            0.5 * m.rig.drum_diameter * px_per_m};
  }
  source = "found by vision (Hough circle, no centre or radius given)";
  return vision::findDrumCircle(e.drum_image);
}

DrumPhoto measurePhoto(const ExperimentSource& e) {
  DrumPhoto p;
  const bool scaled = e.camera.mapping.valid();
  const double given = scaled ? e.camera.mapping.pxPerMetreAt({0, 0}) : 0;
  p.circle = drumCircle(e, given, p.circle_source);
  p.px_per_m = scaled ? e.camera.mapping.pxPerMetreAt(p.circle.centre)
                      : p.circle.radius / (0.5 * e.record.manifest.rig.drum_diameter);
  p.scale_source = scaled ? "the camera's scale" : "the drum's rim and drum.diameter_mm";
  p.result = vision::measureDrum(e.drum_image, p.circle, p.px_per_m);
  p.mask = vision::drumPhaseMask(e.drum_image, p.result);
  return p;
}

compare::DrumPhaseMask plainMask(const cv::Mat& mask) {
  compare::DrumPhaseMask out;
  out.width = mask.cols;
  out.height = mask.rows;
  out.pixel.assign(mask.datastart, mask.dataend);
  return out;
}

compare::DrumData visionDrumData(const vision::DrumResult& r, const cv::Mat& mask,
                                 double px_per_m) {
  compare::DrumData d;
  d.surface_x = r.surface_x;
  d.surface_h = r.surface_h;
  d.dynamic_angle = r.dynamic_angle;
  d.dynamic_angle_u = r.dynamic_angle_stderr;
  if (r.fit_upper.valid) {
    d.angle_upper = r.angle_upper;
    d.angle_upper_u = r.fit_upper.angle_stderr;
  }
  if (r.fit_lower.valid) {
    d.angle_lower = r.angle_lower;
    d.angle_lower_u = r.fit_lower.angle_stderr;
  }
  d.occupied_fraction = r.occupied_fraction;
  // One pixel of the surface's place along its length, over the window's pixels.
  const int inside = cv::countNonZero(mask);
  if (inside > 0) d.occupied_fraction_u = double(r.surface_px.size()) / inside;
  d.surface_height_uncertainty = 1 / px_per_m;
  d.mask = plainMask(mask);
  return d;
}

// The rig's own measurement (the particles' upper envelope), in the image's x.
compare::DrumData particleDrumData(const sim::rigs::DrumMeasurement& m, bool mirrored) {
  compare::DrumData d;
  const sim::rigs::DrumSurface& s = m.surface;
  for (size_t k = 0; k < s.x.size(); ++k) {
    const size_t i = mirrored ? s.x.size() - 1 - k : k;
    if (std::isnan(s.h[i])) continue;
    d.surface_x.push_back(mirrored ? -s.x[i] : s.x[i]);
    d.surface_h.push_back(s.h[i]);
  }
  if (m.samples > 0) {
    d.dynamic_angle = m.dynamic_angle;
    d.dynamic_angle_u = m.dynamic_angle_std;
  }
  return d;
}

// The rig with the recording's speed and fill (the photo's when the manifest gives none).
DrumInputs drumInputs(const TwinOptions& o, const ExperimentSource& e, const DrumPhoto& photo,
                      RigSelection& rig, std::vector<std::string>& overrides) {
  overrides = rigOverrides(o, e, rig);
  if (e.record.manifest.rig.fill_fraction <= 0)
    overrides.insert(overrides.begin() + static_cast<std::ptrdiff_t>(rig.overrides.size()),
                     "fill.fraction=" + numberText(photo.result.occupied_fraction, 4));
  return sim::rigs::loadRigInputs<sim::rigs::DrumRigDef>(
      rig.rig_file, materialFor(o.material, e.record.manifest, e.folder), overrides,
      sim::rigs::readDrumRig);
}

struct DrumReplicate {
  sim::rigs::DrumMeasurement measurement;
  std::unique_ptr<DrumViewAverage> view;
};

DrumReplicate runDrumReplicate(const DrumInputs& in, const DrumView& view,
                               const RunProgress& progress) {
  DrumReplicate r;
  r.view = std::make_unique<DrumViewAverage>(view);
  const sim::rigs::DrumScene scene = sim::rigs::buildDrumScene(in.rig, in.material);
  const double aim = scene.def.end_time;
  auto report = [&](const sim::Simulation& s) {
    if (progress) progress("drum", 0.0, s.time(), s.stepCount(), aim);
  };
  r.measurement = sim::rigs::runDrum(scene, in.rig, report, nullptr, {},
                                     [&](const sim::rigs::SphereSet& s) { r.view->add(s); });
  return r;
}

// The photo with both surfaces drawn: the experiment's red, the simulation's blue.
cv::Mat overlayImage(const cv::Mat& photo, const vision::DrumResult& exp,
                     const vision::DrumResult& sim) {
  cv::Mat out = photo.clone();
  auto draw = [&](const vision::DrumResult& r, cv::Scalar colour) {
    std::vector<cv::Point> pts;
    for (const cv::Point2d& p : r.surface_px) pts.push_back({cvRound(p.x), cvRound(p.y)});
    cv::polylines(out, pts, false, colour, 2, cv::LINE_AA);
  };
  draw(exp, {0, 0, 230});
  draw(sim, {230, 90, 0});
  return out;
}

// Per pixel: both powder dark grey, both empty white, photo only red, simulation only blue,
// outside the drum light grey.
cv::Mat differenceImage(const cv::Mat& exp_mask, const cv::Mat& sim_mask) {
  cv::Mat out(exp_mask.size(), CV_8UC3, cv::Scalar(225, 225, 225));
  for (int v = 0; v < out.rows; ++v)
    for (int u = 0; u < out.cols; ++u) {
      const uchar a = exp_mask.at<uchar>(v, u), b = sim_mask.at<uchar>(v, u);
      if (a == 0 && b == 0) continue;
      cv::Vec3b& px = out.at<cv::Vec3b>(v, u);
      px = a == b   ? (a == 2 ? cv::Vec3b(60, 60, 60) : cv::Vec3b(255, 255, 255))
           : a == 2 ? cv::Vec3b(40, 40, 220)
                    : cv::Vec3b(220, 120, 30);
    }
  return out;
}

// OUTPUT/predictions.json (deg), when there are predictions.
void writePredictions(const std::string& output, const std::vector<DrumPrediction>& ps,
                      const std::string& posterior) {
  if (ps.empty()) return;
  nlohmann::json j = nlohmann::json::array();
  for (const DrumPrediction& p : ps)
    j.push_back({{"rpm", p.rpm},
                 {"dynamic_angle_deg", p.angle / units::deg},
                 {"uncertainty_deg", p.u / units::deg},
                 {"posterior_uncertainty_deg", p.u_posterior / units::deg},
                 {"scatter_deg", p.u_scatter / units::deg},
                 {"runs", p.runs}});
  writeFileAtomically((fs::path(output) / "predictions.json").string(),
                      nlohmann::json{{"posterior", posterior}, {"predictions", j}}.dump(2) + "\n");
}

void addFrame(compare::Observables& side, double time, const cv::Mat& image,
              const std::string& caption) {
  side.images.frames.push_back({time, encodePng(image), "", caption});
}

void writeFigure(TwinResult& result, const std::string& output, const std::string& name,
                 const cv::Mat& image) {
  const std::string path = (fs::path(output) / "figures" / name).string();
  vision::writeImageAtomically(path, image);
  result.figures.push_back(path);
}

// The simulation side's provenance: inputs, the fill and the view.
void simulationProvenance(compare::Provenance& p, const DrumInputs& in,
                          const std::vector<std::string>& overrides, const RigSelection& rig,
                          const sim::rigs::DrumMeasurement& first, int samples) {
  addRunInputs(p, rig.rig_file, in.sources.material_path, overrides, in.material);
  p.kind = "simulation (rendered silhouettes, time-averaged, + vision)";
  p.parameters.push_back({"rig chosen by", rig.reason});
  p.parameters.push_back({"rpm", numberText(in.rig.rpm, 6)});
  p.parameters.push_back({"fill.fraction", numberText(in.rig.fill_fraction, 4)});
  p.parameters.push_back({"particles", std::to_string(first.particles)});
  p.parameters.push_back({"size_scale", numberText(in.material.size_scale, 4)});
  p.parameters.push_back({"samples averaged", std::to_string(samples)});
}

// The photo's measurement of a rendered average: its dynamic angle (rad).
double renderedAngle(const DrumViewAverage& view, const DrumPhoto& photo) {
  return vision::measureDrum(view.image(), photo.circle, photo.px_per_m).dynamic_angle;
}

// One prediction run: the rig at `rpm` with `extra` overrides (a posterior parameter moved).
struct PredictionRun {
  double rpm = 0;
  int parameter = -1;  // -1: the material as given
  double value = 0;    // the parameter's value in this run
  double angle = 0;    // rad, rendered + vision
  double scatter = 0;  // rad, the rig's sample standard deviation / sqrt(samples)
};

std::vector<PredictionRun> predictionRuns(const TwinOptions& o, const Posterior* posterior) {
  std::vector<PredictionRun> runs;
  for (double rpm : o.predict_rpm) {
    runs.push_back({rpm, -1, 0, 0, 0});
    if (!posterior) continue;
    for (size_t k = 0; k < posterior->parameters.size(); ++k) {
      const PosteriorParameter& p = posterior->parameters[k];
      runs.push_back({rpm, int(k), p.median + p.sigma, 0, 0});
      runs.push_back({rpm, int(k), std::max(0.0, p.median - p.sigma), 0, 0});
    }
  }
  return runs;
}

DrumPrediction combineRuns(const std::vector<PredictionRun>& runs, size_t first,
                           const Posterior* posterior) {
  DrumPrediction d;
  const PredictionRun& base = runs[first];
  d.rpm = base.rpm;
  d.angle = base.angle;
  d.u_scatter = base.scatter;
  d.runs = 1;
  if (posterior) {
    std::vector<double> g;
    for (size_t k = 0; k < posterior->parameters.size(); ++k) {
      const PredictionRun& plus = runs[first + 1 + 2 * k];
      const PredictionRun& minus = runs[first + 2 + 2 * k];
      g.push_back((plus.angle - minus.angle) * posterior->parameters[k].sigma /
                  (plus.value - minus.value));
      d.runs += 2;
    }
    d.u_posterior = posteriorUncertainty(g, posterior->correlation);
  }
  d.u = std::hypot(d.u_posterior, d.u_scatter);
  return d;
}

// The dynamic angle at each of o.predict_rpm (drum_prediction.h), the runs `jobs` at a time.
std::vector<DrumPrediction> predictAngles(const TwinOptions& o, const DrumInputs& in,
                                          const RigSelection& rig,
                                          const std::vector<std::string>& overrides,
                                          const DrumView& view, const DrumPhoto& photo) {
  if (o.predict_rpm.empty()) return {};
  const std::optional<Posterior> posterior =
      o.posterior.empty() ? std::nullopt : std::optional<Posterior>(readPosterior(o.posterior));
  const Posterior* post = posterior ? &*posterior : nullptr;
  std::vector<PredictionRun> runs = predictionRuns(o, post);
  const size_t jobs = replicateJobs(runs.size(), o.replicate_jobs, o.threads);
  forEachReplicate(runs.size(), jobs, [&](size_t k) {
    PredictionRun& r = runs[k];
    std::vector<std::string> ov = overrides;
    ov.push_back("drum.rpm=" + numberText(r.rpm));
    if (r.parameter >= 0)
      ov.push_back(post->parameters[size_t(r.parameter)].key + "=" + numberText(r.value, 10));
    DrumInputs ink = sim::rigs::loadRigInputs<sim::rigs::DrumRigDef>(
        rig.rig_file, in.sources.material_path, ov, sim::rigs::readDrumRig);
    ink.rig.run.threads = threadsPerReplicate(in.rig.run.threads, o.threads, jobs);
    const DrumReplicate rep = runDrumReplicate(ink, view, {});
    r.angle = renderedAngle(*rep.view, photo);
    const auto& m = rep.measurement;
    r.scatter = m.samples > 1 ? m.dynamic_angle_std / std::sqrt(double(m.samples)) : 0;
  });
  std::vector<DrumPrediction> out;
  const size_t per_rpm = runs.size() / o.predict_rpm.size();
  for (size_t i = 0; i < o.predict_rpm.size(); ++i)
    out.push_back(combineRuns(runs, i * per_rpm, post));
  return out;
}

}  // namespace

TwinResult runDrumTwin(const TwinOptions& o, const ExperimentSource& e) {
  const auto t0 = std::chrono::steady_clock::now();
  // 1. The photo.
  const DrumPhoto photo = measurePhoto(e);
  RigSelection rig;
  std::vector<std::string> overrides;
  const DrumInputs in = drumInputs(o, e, photo, rig, overrides);
  compare::CompareSettings settings = compareSettings(o, e);
  const std::vector<std::string> early = warningsBeforeRun(e, in.sources.warnings, o.warn);
  DrumView view;
  view.size = e.drum_image.size();
  view.centre = photo.circle.centre;
  view.px_per_m = photo.px_per_m;
  view.radius_px = photo.circle.radius;
  view.mirrored = photo.result.rises_to_right;  // positive rpm raises the powder on -x
  view.empty_level = photo.result.empty_level;
  view.material_level = photo.result.material_level;

  // 2. The replicates, each averaging its samples' silhouettes.
  TwinResult result;
  result.seeds = replicateSeeds(in.rig.run.seed, o.replicates);
  const size_t jobs = replicateJobs(o.replicates, o.replicate_jobs, o.threads);
  std::vector<DrumReplicate> reps(o.replicates);
  const auto t_sim = std::chrono::steady_clock::now();
  forEachReplicate(o.replicates, jobs, [&](size_t k) {
    DrumInputs ink = in;
    ink.rig.run.seed = result.seeds[k];
    ink.rig.run.threads = threadsPerReplicate(in.rig.run.threads, o.threads, jobs);
    reps[k] = runDrumReplicate(ink, view, replicateProgress(o.progress, k, o.replicates, jobs));
  });
  result.simulation_wall_time = secondsSince(t_sim);
  DrumViewAverage mean(view);
  for (const DrumReplicate& r : reps) mean.merge(*r.view);
  if (mean.samples() == 0)
    GT_INPUT_ERROR((InputLocation{rig.rig_file, 0, 0, "measure.window_s"}),
                   "the simulation took no free-surface samples");

  // 3. The rendering through the same vision measurement (the photo's circle).
  const cv::Mat rendering = mean.image();
  const vision::DrumResult sim = vision::measureDrum(rendering, photo.circle, photo.px_per_m);
  const cv::Mat sim_mask = vision::drumPhaseMask(rendering, sim);

  compare::Observables exp_side, sim_side;
  exp_side.label = "experiment";
  exp_side.provenance = experimentProvenance(e);
  exp_side.provenance.parameters.push_back({"drum circle", photo.circle_source});
  exp_side.provenance.parameters.push_back({"scale", photo.scale_source});
  exp_side.drum = visionDrumData(photo.result, photo.mask, photo.px_per_m);
  sim_side.label = "simulation";
  simulationProvenance(sim_side.provenance, in, overrides, rig, reps[0].measurement,
                       mean.samples());
  addReplicateProvenance(sim_side.provenance, result.seeds, jobs);
  sim_side.drum = visionDrumData(sim, sim_mask, photo.px_per_m);
  if (reps.size() > 1) {  // the replicates' scatter of the dynamic angle, as its uncertainty
    double sum = 0, sum2 = 0;
    for (const DrumReplicate& r : reps) {
      sum += r.measurement.dynamic_angle;
      sum2 += r.measurement.dynamic_angle * r.measurement.dynamic_angle;
    }
    const double n = double(reps.size());
    sim_side.drum->dynamic_angle_u = std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1)) / n);
  }
  addFrame(exp_side, 0, e.drum_image, "photo: " + e.drum_image_name);
  addFrame(sim_side, 0, rendering,
           "simulation: " + std::to_string(mean.samples()) + " samples averaged");
  const cv::Mat overlay = overlayImage(e.drum_image, photo.result, sim);
  const cv::Mat difference = differenceImage(photo.mask, sim_mask);
  addFrame(exp_side, 1, overlay, "surfaces: photo red, simulation blue");
  addFrame(sim_side, 1, difference,
           "pixels: both powder grey, photo only red, simulation only blue");
  settings.image_times = {0, 1};

  // 4. Compare and write; the particles' own surface is the vision error's reference.
  compare::Observables particles;
  particles.label = "simulation (particles)";
  particles.drum = particleDrumData(reps[0].measurement, view.mirrored);
  compare::Observables rendered_first;
  rendered_first.label = "simulation (rendered + vision)";
  {
    const cv::Mat first = reps[0].view->image();
    const vision::DrumResult r0 = vision::measureDrum(first, photo.circle, photo.px_per_m);
    rendered_first.drum = visionDrumData(r0, vision::drumPhaseMask(first, r0), photo.px_per_m);
    rendered_first.drum->mask.reset();
  }
  result.comparison = compare::compareObservables(exp_side, sim_side, settings);
  result.comparison.vision_error =
      compare::compareObservables(particles, rendered_first, settings).metrics;
  result.comparison.simulation_rendered = particles;
  result.comparison.warnings.insert(result.comparison.warnings.begin(), early.begin(), early.end());
  for (const std::string& w : photo.result.warnings)
    result.comparison.warnings.push_back("photo: " + w);
  for (const std::string& w : sim.warnings)
    result.comparison.warnings.push_back("rendered simulation: " + w);
  for (size_t k = 0; k < reps.size(); ++k)
    addReplicateWarnings(result.comparison.warnings, reps[k].measurement.warnings, result.seeds[k],
                         reps.size());

  fs::create_directories(fs::path(o.output) / "figures");
  cv::Mat pair;
  cv::hconcat(e.drum_image, rendering, pair);
  writeFigure(result, o.output, "drum_side_by_side.png", pair);
  writeFigure(result, o.output, "drum_surfaces.png", overlay);
  writeFigure(result, o.output, "drum_difference.png", difference);
  writeOutputs(o.output, result);
  result.predictions = predictAngles(o, in, rig, overrides, view, photo);
  writePredictions(o.output, result.predictions, o.posterior);
  result.wall_time = secondsSince(t0);
  return result;
}

}  // namespace graintwin::twin
