// graintwin vision profile|video|drum|hopper: observables from lab photos and recordings
// (docs/vision.md). Each prints its observables as JSON on stdout (keys of observables.md, units
// in the key names) and writes the table and overlay it is asked for, atomically.
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.h"
#include "graintwin/core/atomic_file.h"
#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/camera_config.h"
#include "graintwin/vision/drum.h"
#include "graintwin/vision/frame_source.h"
#include "graintwin/vision/hopper.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/observables_json.h"
#include "graintwin/vision/overlay.h"
#include "graintwin/vision/pile_image.h"
#include "graintwin/vision/scale_targets.h"
#include "graintwin/vision/undistorter.h"
#include "graintwin/vision/video_analysis.h"

namespace graintwin::app {

namespace {

using namespace graintwin::vision;

// Options every vision sub-command shares: where the camera model comes from.
struct CameraOptions {
  std::string manifest;            // --manifest m.toml ([camera] table)
  double px_per_mm = 0;            // --scale PX_PER_MM
  std::vector<int> roi;            // --roi X Y W H (px)
  std::optional<double> base_row;  // --base-row PX
  double fps = 0;                  // --fps (video)
};

struct SegmentOptions {
  std::string background;                  // --background IMG
  std::string method;                      // --method background|otsu|adaptive ("" = auto)
  bool no_shadow_suppression = false;      // --no-shadow-suppression
  bool material_brighter = false;          // --material-brighter (otsu/adaptive/drum)
  std::vector<double> window{0.15, 0.85};  // --window LOW HIGH (fractions of the pile height)
  double grid_mm = 1.0;                    // --grid-mm
};

struct OutputOptions {
  std::string table;    // -o FILE.csv
  std::string overlay;  // --overlay FILE.png
  std::string json;     // --json FILE.json (besides stdout)
};

void addCameraOptions(CLI::App& cmd, CameraOptions& c) {
  auto* m = cmd.add_option("--manifest", c.manifest, "experiment manifest with a [camera] table")
                ->check(CLI::ExistingFile);
  auto* s =
      cmd.add_option("--scale", c.px_per_mm, "pixel scale in px per mm (instead of a manifest)")
          ->check(CLI::PositiveNumber);
  m->excludes(s);
  cmd.add_option("--roi", c.roi, "region of interest X Y W H in px")->expected(4);
  cmd.add_option("--base-row", c.base_row,
                 "image row of the base in px (default: found at the toes)");
}

void addSegmentOptions(CLI::App& cmd, SegmentOptions& s) {
  cmd.add_option("--background", s.background, "background frame (empty rig) for subtraction")
      ->check(CLI::ExistingFile);
  cmd.add_option("--method", s.method,
                 "segmentation: background, otsu or adaptive "
                 "(default: background with --background, else otsu)")
      ->check(CLI::IsMember({"background", "otsu", "adaptive"}));
  cmd.add_flag("--no-shadow-suppression", s.no_shadow_suppression,
               "keep darker-same-colour pixels as material");
  cmd.add_flag("--material-brighter", s.material_brighter,
               "the material is brighter than the backdrop (otsu, adaptive, drum)");
  cmd.add_option("--window", s.window, "flank-fit window LOW HIGH, fractions of the pile height")
      ->expected(2);
  cmd.add_option("--grid-mm", s.grid_mm, "profile grid step in mm")->check(CLI::PositiveNumber);
}

void addOutputOptions(CLI::App& cmd, OutputOptions& o, const std::string& table_help) {
  cmd.add_option("-o,--output", o.table, table_help);
  cmd.add_option("--overlay", o.overlay, "image with mask outline, profile and fitted lines (PNG)");
  cmd.add_option("--json", o.json, "also write the JSON printed on stdout to this file");
}

// Fill height of the column before release (m): --fill-height-mm, else the manifest's
// rig.fill_height_mm; 0 when unknown.
double fillHeight(double option_mm, const std::string& manifest) {
  if (option_mm > 0) return option_mm * units::mm;
  if (manifest.empty()) return 0;
  const ConfigTable root = ConfigTable::fromFile(manifest);
  if (!root.contains("rig")) return 0;
  const ConfigTable rig = root.table("rig");
  return rig.contains("fill_height_mm")
             ? rig.number("fill_height_mm", Range::positive()) * units::mm
             : 0;
}

CameraModel cameraFrom(const CameraOptions& c) {
  CameraModel cam = c.manifest.empty() ? CameraModel{} : cameraFromManifest(c.manifest);
  if (c.px_per_mm > 0) cam.mapping = PlaneMapping::fromScale(c.px_per_mm / units::mm);
  if (!c.roi.empty()) {
    if (c.roi[2] <= 0 || c.roi[3] <= 0)
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "--roi"}), "width and height must be positive");
    cam.roi = cv::Rect(c.roi[0], c.roi[1], c.roi[2], c.roi[3]);
  }
  if (c.base_row) cam.base_row = *c.base_row;
  if (c.fps > 0) cam.fps = c.fps;
  return cam;
}

PileImageOptions measurementFrom(const SegmentOptions& s, bool have_background) {
  PileImageOptions o;
  const std::string method =
      s.method.empty() ? (have_background ? "background" : "otsu") : s.method;
  o.segmentation.method = method == "background" ? SegmentationMethod::background
                          : method == "otsu"     ? SegmentationMethod::otsu
                                                 : SegmentationMethod::adaptive;
  if (o.segmentation.method == SegmentationMethod::background && !have_background)
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "--method"}),
                   "--method background needs --background IMG");
  o.segmentation.suppress_shadows = !s.no_shadow_suppression;
  o.segmentation.material_darker = !s.material_brighter;
  if (!(s.window[0] >= 0 && s.window[0] < s.window[1] && s.window[1] <= 1))
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "--window"}),
                   "expected 0 <= LOW < HIGH <= 1 (fractions of the pile height)");
  o.window = {s.window[0], s.window[1]};
  o.grid_step = s.grid_mm * units::mm;
  return o;
}

// Loads, checks against the manifest's resolution and undistorts one image.
cv::Mat prepareImage(const std::string& path, const CameraModel& cam) {
  cv::Mat img = loadImage(path);
  if (cam.resolution) requireImageSize(img, *cam.resolution, path);
  return undistortIfNeeded(cam, img);
}

void emit(const nlohmann::json& j, const OutputOptions& o) {
  const std::string text = j.dump(2) + "\n";
  if (!o.json.empty()) writeFileAtomically(o.json, text);
  std::cout << text;
}

// --- profile -------------------------------------------------------------------------------

struct ProfileArgs {
  std::string image;
  double fill_height_mm = 0;  // --fill-height-mm (column_failed)
  CameraOptions camera;
  SegmentOptions segment;
  OutputOptions out;
};

void runProfile(const ProfileArgs& a) {
  CameraModel cam = cameraFrom(a.camera);
  const cv::Mat image = prepareImage(a.image, cam);
  const cv::Mat background =
      a.segment.background.empty() ? cv::Mat() : prepareImage(a.segment.background, cam);
  if (!background.empty() && background.size() != image.size())
    GT_INPUT_ERROR((InputLocation{a.segment.background, 0, 0, "--background"}),
                   "background frame and image differ in size");
  resolveScale(cam, image);
  const PileImageResult r =
      measurePileImage(image, background, cam, measurementFrom(a.segment, !background.empty()));
  if (!a.out.table.empty()) writeFileAtomically(a.out.table, profileCsv(r.profile));
  if (!a.out.overlay.empty())
    writeImageAtomically(a.out.overlay, drawPileOverlay(image, r, cam.mapping));
  nlohmann::json j = pileObservablesJson(r.observables, r.profile);
  // observables.md: the column failed when the pile is lower than 90 % of the fill height.
  const double fill = fillHeight(a.fill_height_mm, a.camera.manifest);
  j["column_failed"] =
      fill > 0 ? nlohmann::json(r.observables.pile_height < 0.9 * fill) : nlohmann::json(nullptr);
  j["source"] = {
      {"image", a.image},
      {"px_per_mm", cam.mapping.pxPerMetreAt({image.cols / 2.0, image.rows / 2.0}) * units::mm}};
  emit(j, a.out);
}

// --- video ---------------------------------------------------------------------------------

struct VideoArgs {
  std::string source;
  CameraOptions camera;
  SegmentOptions segment;
  OutputOptions out;
  std::string mode = "pile";
  int every = 1;
  int first_index = -1;
};

// The first frame of the recording (for a scale target measured in the frames).
cv::Mat firstFrame(const VideoArgs& a) {
  FrameSource src(a.source, a.first_index >= 0 ? std::optional<int>(a.first_index) : std::nullopt);
  return *src.next();
}

void runVideo(const VideoArgs& a) {
  CameraModel cam = cameraFrom(a.camera);
  FrameSource src(a.source, a.first_index >= 0 ? std::optional<int>(a.first_index) : std::nullopt);
  const cv::Mat background =
      a.segment.background.empty() ? cv::Mat() : loadImage(a.segment.background);
  VideoOptions o;
  o.mode = a.mode == "onset"    ? VideoMode::onset
           : a.mode == "hopper" ? VideoMode::hopper
                                : VideoMode::pile;
  o.every = a.every;
  if (o.mode != VideoMode::onset) {
    o.measurement = measurementFrom(a.segment, !background.empty());
    if (!cam.mapping.valid()) resolveScale(cam, firstFrame(a));  // a scale target in the frames
  }
  const VideoAnalysis v = analyseVideo(src, cam, background, o);
  if (!a.out.table.empty()) writeFileAtomically(a.out.table, videoTimeSeriesCsv(v, o.mode));
  nlohmann::json j;
  j["frames"] = v.frames.size();
  j["fps"] = v.fps;
  j["release_frame"] = v.onset_frame >= 0 ? nlohmann::json(v.onset_frame) : nlohmann::json(nullptr);
  j["release_time_s"] = v.onset_frame >= 0 ? nlohmann::json(v.onset_time) : nlohmann::json(nullptr);
  j["noise_sigma_grey"] = v.noise_sigma;
  std::vector<std::string> warnings;
  if (v.onset_frame < 0) warnings.push_back("no motion onset found: no release in the recording?");
  int unmeasured = 0;
  for (const auto& f : v.frames)
    unmeasured += (o.mode != VideoMode::onset && !f.measured && f.status != "skipped");
  if (unmeasured)
    warnings.push_back(std::to_string(unmeasured) +
                       " frame(s) could not be measured (see status in the table)");
  if (o.mode == VideoMode::hopper && v.last_hopper)
    j["last_frame"] = hopperObservablesJson(*v.last_hopper);
  if (o.mode == VideoMode::pile && v.last_pile)
    j["last_frame"] = pileObservablesJson(v.last_pile->observables, v.last_pile->profile);
  if (!a.out.overlay.empty() && v.last_measured_frame >= 0) {
    // The overlay shows the last measured frame.
    FrameSource again(a.source,
                      a.first_index >= 0 ? std::optional<int>(a.first_index) : std::nullopt);
    cv::Mat last;
    for (int k = 0; k <= v.last_measured_frame; ++k) last = *again.next();
    last = undistortIfNeeded(cam, last);
    writeImageAtomically(a.out.overlay, o.mode == VideoMode::pile
                                            ? drawPileOverlay(last, *v.last_pile, cam.mapping)
                                            : drawHopperOverlay(last, *v.last_hopper, cam.mapping));
  }
  j["warnings"] = warnings;
  emit(j, a.out);
}

// --- drum ----------------------------------------------------------------------------------

struct DrumArgs {
  std::string source;  // an image, or a video / pattern to average
  CameraOptions camera;
  OutputOptions out;
  std::vector<double> centre;        // --centre U V (px)
  double radius = 0;                 // --radius R (px)
  std::vector<double> radius_range;  // --radius-range MIN MAX (px)
  bool material_brighter = false;
};

// A single image, or the average of every frame of a recording (time-averaged drum).
cv::Mat drumImage(const std::string& source, const CameraModel& cam, int& frames) {
  FrameSource src(source);
  cv::Mat sum;
  frames = 0;
  while (auto f = src.next()) {
    if (cam.resolution) requireImageSize(*f, *cam.resolution, source);
    cv::Mat fl;
    undistortIfNeeded(cam, *f).convertTo(fl, CV_32FC3);
    if (sum.empty())
      sum = fl;
    else if (fl.size() != sum.size())
      GT_INPUT_ERROR((InputLocation{source, 0, 0, ""}), "frames differ in size");
    else
      sum += fl;
    ++frames;
  }
  cv::Mat avg;
  sum.convertTo(avg, CV_8UC3, 1.0 / frames);
  return avg;
}

void runDrum(const DrumArgs& a) {
  CameraModel cam = cameraFrom(a.camera);
  const bool recording =
      a.source.find('%') != std::string::npos ||
      !(a.source.ends_with(".png") || a.source.ends_with(".jpg") || a.source.ends_with(".jpeg") ||
        a.source.ends_with(".tif") || a.source.ends_with(".tiff") || a.source.ends_with(".bmp"));
  int frames = 1;
  const cv::Mat image = recording ? drumImage(a.source, cam, frames) : prepareImage(a.source, cam);
  resolveScale(cam, image);
  DrumCircle circle;
  if (!a.centre.empty()) {
    if (a.radius <= 0)
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "--radius"}), "--centre needs --radius");
    circle = {{a.centre[0], a.centre[1]}, a.radius};
  } else {
    const double lo =
        a.radius_range.empty() ? 0.2 * std::min(image.cols, image.rows) : a.radius_range[0];
    const double hi =
        a.radius_range.empty() ? 0.5 * std::min(image.cols, image.rows) : a.radius_range[1];
    circle = findDrumCircle(image, lo, hi);
  }
  DrumOptions o;
  o.material_darker = !a.material_brighter;
  const double px_per_m = cam.mapping.pxPerMetreAt(circle.centre);
  const DrumResult r = measureDrum(image, circle, px_per_m, o);
  if (!a.out.table.empty()) {
    std::ostringstream s;
    s << "x_mm,h_mm\n";
    for (size_t i = 0; i < r.surface_x.size(); ++i)
      s << r.surface_x[i] / units::mm << "," << r.surface_h[i] / units::mm << "\n";
    writeFileAtomically(a.out.table, s.str());
  }
  if (!a.out.overlay.empty())
    writeImageAtomically(a.out.overlay, drawDrumOverlay(image, r, px_per_m));
  nlohmann::json j = drumObservablesJson(r);
  j["frames_averaged"] = frames;
  emit(j, a.out);
}

// --- hopper --------------------------------------------------------------------------------

void runHopper(const ProfileArgs& a) {
  CameraModel cam = cameraFrom(a.camera);
  const cv::Mat image = prepareImage(a.image, cam);
  const cv::Mat background =
      a.segment.background.empty() ? cv::Mat() : prepareImage(a.segment.background, cam);
  resolveScale(cam, image);
  const HopperImageResult r =
      measureHopperImage(image, background, cam, measurementFrom(a.segment, !background.empty()));
  if (!a.out.table.empty()) writeFileAtomically(a.out.table, profileCsv(r.surface));
  if (!a.out.overlay.empty())
    writeImageAtomically(a.out.overlay, drawHopperOverlay(image, r, cam.mapping));
  emit(hopperObservablesJson(r), a.out);
}

}  // namespace

void addVisionCommands(CLI::App& app) {
  auto* vision = app.add_subcommand("vision", "observables from lab photos and recordings");
  vision->require_subcommand(1);

  auto profile = std::make_shared<ProfileArgs>();
  auto* p = vision->add_subcommand(
      "profile", "pile profile, flank angles, height and base width of a side view");
  p->add_option("IMAGE", profile->image, "side-view photo of the pile")->required();
  addCameraOptions(*p, profile->camera);
  addSegmentOptions(*p, profile->segment);
  addOutputOptions(*p, profile->out, "profile table x_mm,h_mm (CSV)");
  p->add_option(
       "--fill-height-mm", profile->fill_height_mm,
       "fill height of the column (default: the manifest's rig.fill_height_mm), for column_failed")
      ->check(CLI::PositiveNumber);
  p->callback([profile] { runProfile(*profile); });

  auto video = std::make_shared<VideoArgs>();
  auto* v =
      vision->add_subcommand("video", "per-frame observables and the release frame of a recording");
  v->add_option("VIDEO_OR_PATTERN", video->source,
                "video file or numbered images (frames/f_%04d.png)")
      ->required();
  addCameraOptions(*v, video->camera);
  v->add_option("--fps", video->camera.fps, "frame rate (overrides the manifest and the container)")
      ->check(CLI::PositiveNumber);
  addSegmentOptions(*v, video->segment);
  addOutputOptions(*v, video->out, "time series, one row per frame (CSV)");
  v->add_option("--mode", video->mode, "pile (default), hopper or onset (event only)")
      ->check(CLI::IsMember({"pile", "hopper", "onset"}));
  v->add_option("--every", video->every, "measure every N-th frame (the event uses all)")
      ->check(CLI::PositiveNumber);
  v->add_option("--first-index", video->first_index,
                "first index of an image sequence (default: found)");
  v->callback([video] { runVideo(*video); });

  auto drum = std::make_shared<DrumArgs>();
  auto* d = vision->add_subcommand("drum", "free surface and dynamic angle in a rotating drum");
  d->add_option("IMAGE", drum->source, "an image, or a video / numbered images to time-average")
      ->required();
  addCameraOptions(*d, drum->camera);
  addOutputOptions(*d, drum->out, "free surface x_mm,h_mm in the drum's frame (CSV)");
  d->add_option("--centre", drum->centre, "drum centre U V in px (default: found by Hough)")
      ->expected(2);
  d->add_option("--radius", drum->radius, "drum inner radius in px (with --centre)");
  d->add_option("--radius-range", drum->radius_range, "search radii MIN MAX in px")->expected(2);
  d->add_flag("--material-brighter", drum->material_brighter,
              "the material is brighter than the empty drum");
  d->callback([drum] { runDrum(*drum); });

  auto hopper = std::make_shared<ProfileArgs>();
  auto* h = vision->add_subcommand("hopper",
                                   "drained angle and free surface inside a flat-bottomed hopper");
  h->add_option("IMAGE", hopper->image, "photo of the hopper (region of interest: its interior)")
      ->required();
  addCameraOptions(*h, hopper->camera);
  addSegmentOptions(*h, hopper->segment);
  addOutputOptions(*h, hopper->out, "surface table x_mm,h_mm (CSV)");
  h->callback([hopper] { runHopper(*hopper); });
}

}  // namespace graintwin::app
