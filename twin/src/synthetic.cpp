#include "graintwin/twin/synthetic.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/core/utc_time.h"
#include "graintwin/ingest/experiment.h"
#include "graintwin/ingest/manifest.h"
#include "graintwin/sim/rigs/slump_report.h"
#include "graintwin/vision/camera_config.h"
#include "graintwin/vision/image_io.h"

#include "graintwin/core/number_text.h"
#include "synthetic_files.h"

#ifndef GRAINTWIN_VERSION
#define GRAINTWIN_VERSION "unknown"
#endif

namespace graintwin::twin {

namespace fs = std::filesystem;

namespace {

// The manifest; files.frame_count when `frame_count` > 0 (so that frames lost at the end of the
// sequence are noticed, docs/manifest.md).
std::string manifestText(const SyntheticOptions& o, const sim::rigs::SlumpInputs& in,
                         const SyntheticCamera& c, int release_frame, int frame_count) {
  const auto& r = in.rig;
  const double u0 = c.origin_u >= 0 ? c.origin_u : 0.5 * (c.width - 1);
  const double v0 = c.origin_v >= 0 ? c.origin_v : c.height - 30.0;
  std::ostringstream s;
  s << "# SYNTHETIC: made by graintwin make-synthetic (simulator + renderer), not measured.\n"
    << "# rig.toml and material.toml are the descriptions as run; README.md says how.\n"
    << "schema_version = 1\n\n[experiment]\n"
    << "id = \"" << (o.id.empty() ? r.name + "-synthetic-" + std::to_string(o.seed) : o.id)
    << "\"\ndate = \"" << utcTimestampNow().substr(0, 10) << "\"\n"
    << "operator = \"graintwin make-synthetic (synthetic)\"\n"
    << "notes = \"Synthetic recording: the simulator's " << r.name << " rig rendered by vision's "
    << "renderer, run.seed = " << o.seed << "\"\n\n"
    << "[rig]\ntype = \"slump\"\nname = \"" << r.name << "\"\n\n[rig.tube]\n"
    << "inner_diameter_mm = " << numberText(r.tube_inner_diameter * 1e3, 10) << "\n"
    << "length_mm = " << numberText(r.tube_length * 1e3, 10)
    << "\ngap_mm = " << numberText(r.tube_gap * 1e3, 10)
    << "\n\n[rig.fill]\nheight_mm = " << numberText(r.fill_height * 1e3, 10)
    << "\n\n[rig.release]\n"
    << "type = \"" << (r.release == sim::rigs::ReleaseKind::lift ? "lift" : "swing_arm") << "\"\n";
  if (r.release == sim::rigs::ReleaseKind::lift)
    s << "lift_speed_mm_s = " << numberText(r.lift_speed * 1e3, 10) << "\n";
  s << "\n[rig.base]\ntype = \"" << (r.base == sim::rigs::BaseKind::plate ? "plate" : "granular")
    << "\"\ndiameter_mm = " << numberText(r.base_diameter * 1e3, 10) << "\n\n[material]\n"
    << "name = \"" << in.material.particle.name << "\"\nmaterial_file = \"material.toml\"\n\n"
    << "[camera]\nfps = " << numberText(c.fps, 10) << "\nresolution_px = [" << c.width << ", "
    << c.height << "]\nmm_per_px = " << numberText(c.mm_per_px, 10)
    << "\nbase_row_px = " << numberText(v0, 10) << "\norigin_px = [" << numberText(u0, 10) << ", "
    << numberText(v0, 10)
    << "]\nmodel = \"graintwin renderer (pinhole, level, looking along +y)\"\n\n"
    << "[camera.intrinsics]\nfx = " << numberText(c.focal_px, 10)
    << "\nfy = " << numberText(c.focal_px, 10) << "\ncx = " << numberText(0.5 * (c.width - 1), 10)
    << "\ncy = " << numberText(v0, 10) << "\n\n[files]\nframes = \"frames/frame_%04d.png\"\n";
  if (frame_count > 0) s << "frame_count = " << frame_count << "\n";
  s << "\n[events]\nrelease_frame = " << release_frame << "\n";
  return s.str();
}

vision::CameraEffects effectsFor(const SyntheticCamera& c, std::uint64_t seed) {
  vision::CameraEffects fx;
  fx.blur_sigma = c.blur_sigma;
  fx.illumination_gradient = c.gradient;
  fx.gradient_angle = 0.5;
  fx.noise_sigma = c.noise_sigma;
  fx.noise_seed = seed;
  return fx;
}

std::string readme(const SyntheticOptions& o, const sim::rigs::SlumpInputs& in,
                   const SyntheticResult& r, const sim::rigs::SlumpOutcome& out) {
  std::ostringstream s;
  const auto& c = o.camera;
  s << "# " << fs::path(o.output).filename().string() << ": a synthetic slump recording\n\n"
    << "**Synthetic, not measured.** Made by `graintwin make-synthetic` (graintwin "
    << GRAINTWIN_VERSION << "): the simulator ran the rig `rig.toml` with the material "
    << "`material.toml` (both as run, overrides applied), and vision's renderer drew the "
    << "particles through the camera of `manifest.toml`.\n\n"
    << "    " << o.command_line << "\n\n"
    << "| what | value |\n| --- | --- |\n"
    << "| rig | " << in.rig.name << " (from " << in.rig_path << ") |\n"
    << "| material | " << in.material.particle.name << " (from " << in.material_path << ") |\n";
  for (const auto& ov : in.overrides) s << "| override | `" << ov << "` |\n";
  s << warningRows(in.warnings) << "| run.seed | " << o.seed << " |\n"
    << "| particles | " << out.particles << " (frozen base included) |\n"
    << "| release | t = " << numberText(out.release_time, 10) << " s (fill "
    << (out.fill_at_rest ? "at rest" : "at its time limit") << ") |\n"
    << "| end | t = " << numberText(out.end_time, 10) << " s ("
    << (out.slump_at_rest ? "at rest" : "time limit") << ") |\n"
    << "| camera | " << c.width << " x " << c.height << " px, " << numberText(c.mm_per_px, 10)
    << " mm/px at the axis, pinhole f = " << numberText(c.focal_px, 10) << " px, "
    << numberText(c.fps, 10) << " fps |\n"
    << "| effects | blur " << numberText(c.blur_sigma, 10) << " px, illumination gradient "
    << numberText(c.gradient * 100, 10) << " %, noise " << numberText(c.noise_sigma * 255, 10)
    << "/255 |\n"
    << "| frames | " << r.frames << " (" << c.still_frames
    << " still frames of the filled column at the release state, release frame " << r.release_frame
    << ", one every 1/fps after it, " << c.rest_frames << " at rest), " << r.png_bytes / 1024
    << " KiB of PNG with the background |\n\n"
    << "The still frames are the fill's state at the release (the column at rest), repeated: "
    << "the fill is not rendered while it is poured. The tube (perspex) is not drawn. "
    << "`frames/background.png` is the base without the pile (the twin's background frame). "
    << "`truth.json` holds the rig's own measurements of this run (particles, not images).\n\n"
    << "Twin it (the simulation with the same parameters; docs/twin.md):\n\n"
    << "    graintwin twin " << o.output << " -o out/twin-report\n";
  return s.str();
}

}  // namespace

namespace {

const char* const kSyntheticOperator = "operator = \"graintwin make-synthetic (synthetic)\"";

// Refuses a target that is neither missing, an empty folder, nor an earlier recording.
void checkRecordingTarget(const fs::path& target) {
  const InputLocation at{target.string(), 0, 0, "-o"};
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    GT_INPUT_ERROR(at, "exists and is not a folder; make-synthetic writes a recording folder");
  if (fs::is_empty(target, ec)) return;
  std::ifstream manifest(target / "manifest.toml");
  std::stringstream text;
  text << manifest.rdbuf();
  if (manifest && text.str().find(kSyntheticOperator) != std::string::npos) return;
  GT_INPUT_ERROR(at,
                 "the folder exists, is not empty and is not a recording made by "
                 "make-synthetic (no manifest.toml saying so): refusing to replace it; remove "
                 "it or choose another folder");
}

}  // namespace

RecordingFolder::RecordingFolder(const std::string& target) {
  std::string t = target;  // "out/" names the folder out, beside which the temporary one goes
  while (t.size() > 1 && t.back() == '/') t.pop_back();
  target_ = t;
  checkRecordingTarget(target_);
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  // Appended, not "." + string: GCC 12 warns falsely (-Wrestrict) on that operator+.
  std::string name = ".";
  name += target_.filename().string();
  name += ".tmp." + std::to_string(::getpid());
  temp_ = parent / name;
  std::error_code ec;
  fs::remove_all(temp_, ec);
  fs::create_directories(temp_, ec);
  if (ec)
    GT_INPUT_ERROR((InputLocation{target_.string(), 0, 0, "-o"}),
                   "cannot create a folder beside it (" + temp_.string() + "): " + ec.message());
}

RecordingFolder::~RecordingFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void RecordingFolder::commit() {
  GT_ASSERT(!committed_);
  checkRecordingTarget(target_);  // again: the run took a while
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {  // an earlier recording, or an empty folder: moved aside
    old = temp_.string() + ".old";
    fs::remove_all(old, ec);
    fs::rename(target_, old, ec);
    if (ec)
      throw Error("cannot move " + target_.string() + " aside: " + ec.message(), GT_CODE_LOCATION);
  }
  fs::rename(temp_, target_, ec);
  if (ec) {
    std::error_code back;
    if (!old.empty()) fs::rename(old, target_, back);
    throw Error("cannot rename " + temp_.string() + " to " + target_.string() + ": " + ec.message(),
                GT_CODE_LOCATION);
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

std::string resolvedToml(const std::string& path, const std::vector<std::string>& routed,
                         const std::string& prefix) {
  std::vector<std::string> mine;
  for (const auto& r : routed)
    if (r.rfind(prefix, 0) == 0) mine.push_back(r.substr(prefix.size()));
  return ConfigTable::fromFile(path, mine).toToml() + "\n";
}

void tellInputWarnings(const WarningSink& warn, const std::vector<std::string>& warnings) {
  if (warn)
    for (const std::string& w : warnings) warn(w);
}

void addInputWarnings(nlohmann::json& truth, const std::vector<std::string>& warnings) {
  std::vector<std::string> all = warnings;
  if (truth.contains("warnings"))
    for (const auto& w : truth["warnings"]) all.push_back(w.get<std::string>());
  truth["warnings"] = all;
}

std::string warningRows(const std::vector<std::string>& warnings) {
  std::string rows;
  for (const std::string& w : warnings) rows += "| warning | " + w + " |\n";
  return rows;
}

SyntheticResult makeSyntheticSlump(const SyntheticOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> overrides = o.overrides;
  overrides.push_back("run.seed=" + std::to_string(o.seed));
  sim::rigs::SlumpInputs in = sim::rigs::loadSlumpInputs(o.rig, o.material, overrides);
  if (o.threads >= 0) in.rig.threads = o.threads;
  const SyntheticCamera& c = o.camera;
  if (c.still_frames < 3)
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "--still-frames"}),
                   "vision's release detection needs at least 3 still frames");
  RecordingFolder folder(o.output);  // refuses a target it would not replace, before the run
  tellInputWarnings(o.warn, in.warnings);
  SyntheticResult res;
  res.release_frame = c.still_frames - 1;
  // The render camera comes from the manifest as the twin will read it (the frame count is
  // known after the run).
  const std::string manifest = manifestText(o, in, c, res.release_frame, 0);
  const ingest::ExperimentManifest m = ingest::parseManifest(manifest, o.output + "/manifest.toml");
  const ConfigTable root = ConfigTable::fromString(manifest, m.source);
  const vision::CameraModel cam = vision::cameraFromConfig(root.table("camera"), o.output);
  const vision::RenderCamera rc = renderCameraFor(cam, m.camera, m.source);

  std::vector<double> taus;
  for (int k = 1; k <= static_cast<int>(std::ceil(in.rig.slump_time_limit * c.fps)); ++k)
    taus.push_back(k / c.fps);
  const SlumpCapture cap = runSlumpCapture(in, taus, o.progress);
  const double duration = cap.outcome.end_time - cap.outcome.release_time;

  const fs::path out = folder.path(), frames = out / "frames";
  fs::create_directories(frames);
  const vision::Walls walls =
      slumpBaseWalls(in.rig.base_diameter, -sim::rigs::meanRadius(in.material.size));
  int index = 0;
  auto emit = [&](const SphereFrame& f, bool base_only, const fs::path& path) {
    const cv::Mat img = renderSpheres(f, walls, rc, base_only, effectsFor(c, o.seed + index), 2);
    vision::writeImageAtomically(path.string(), img);
    res.png_bytes += fs::file_size(path);
  };
  auto next = [&] {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", index++);
    return frames / name;
  };
  for (int k = 0; k < c.still_frames; ++k) emit(cap.release, false, next());
  for (size_t k = 0; k < taus.size() && taus[k] <= duration; ++k)
    emit(cap.frames[k], false, next());
  for (int k = 0; k < c.rest_frames; ++k) emit(cap.final_state, false, next());
  res.frames = index;
  emit(cap.final_state, true, frames / "background.png");

  writeFileAtomically((out / "manifest.toml").string(),
                      manifestText(o, in, c, res.release_frame, res.frames));
  writeFileAtomically((out / "rig.toml").string(), resolvedToml(o.rig, in.overrides, "rig:"));
  writeFileAtomically((out / "material.toml").string(),
                      resolvedToml(o.material, in.overrides, "material:"));
  nlohmann::json truth = sim::rigs::slumpObservablesJson(cap.outcome, cap.scene);
  addInputWarnings(truth, in.warnings);
  truth["synthetic"] = true;
  truth["note"] = "the rig's own measurements of the run that made this recording";
  writeFileAtomically((out / "truth.json").string(), truth.dump(2) + "\n");
  res.simulated_time = cap.outcome.end_time;
  res.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFileAtomically((out / "README.md").string(), readme(o, in, res, cap.outcome));
  folder.commit();
  return res;
}

}  // namespace graintwin::twin
