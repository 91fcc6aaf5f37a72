// graintwin vision profile|video|drum|hopper: observables from lab photos and recordings
// (docs/vision.md). Each prints its observables as JSON on stdout (keys of observables.md, units
// in the key names) and writes the table and overlay it is asked for, atomically.
#include <algorithm>
#include <filesystem>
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
#include "graintwin/vision/image_kind.h"
#include "graintwin/vision/observables_json.h"
#include "graintwin/vision/overlay.h"
#include "graintwin/vision/pile_image.h"
#include "graintwin/vision/scale_targets.h"
#include "graintwin/vision/undistorter.h"
#include "graintwin/vision/video_analysis.h"
#include "number_check.h"
#include "vision_batch.h"

namespace graintwin::app {

namespace {

using namespace graintwin::vision;

// Options every vision sub-command shares: where the camera model comes from.
struct CameraOptions {
  std::string manifest;             // --manifest m.toml ([camera] table)
  std::optional<double> px_per_mm;  // --scale PX_PER_MM
  std::vector<int> roi;             // --roi X Y W H (px)
  std::optional<double> base_row;   // --base-row PX
  std::optional<double> fps;        // --fps (video)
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
  auto* s = cmd.add_option("--scale", c.px_per_mm,
                           "pixel scale in px per mm, 1e-6 to 1e6 (instead of a manifest)");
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
  cmd.add_option("--grid-mm", s.grid_mm,
                 "profile grid step in mm, from half a pixel to a tenth of the region's width");
}

void addOutputOptions(CLI::App& cmd, OutputOptions& o, const std::string& table_help) {
  cmd.add_option("-o,--output", o.table, table_help);
  cmd.add_option("--overlay", o.overlay, "image with mask outline, profile and fitted lines (PNG)");
  cmd.add_option("--json", o.json, "also write the JSON printed on stdout to this file");
}

// Fill height of the column before release (m): --fill-height-mm, else the fill of the
// manifest's slump rig ([rig.fill] height_mm, docs/manifest.md); 0 when unknown. The key is
// ingest's (ingest/src/manifest.cpp: readSlump), read here with ConfigTable because this file is
// also compiled into test_vision_cli, which does not link ingest.
double fillHeight(const std::optional<double>& option_mm, const std::string& manifest) {
  if (option_mm) {
    requireNumber(*option_mm, "--fill-height-mm", Range::positive(), "mm");
    return *option_mm * units::mm;
  }
  if (manifest.empty()) return 0;
  const ConfigTable root = ConfigTable::fromFile(manifest);
  const std::optional<ConfigTable> rig = root.optionalTable("rig");
  if (!rig || rig->string("type", "") != "slump") return 0;
  return rig->table("fill").number("height_mm", Range::positive()) * units::mm;
}

std::string sizeText(cv::Size size) {
  return std::to_string(size.width) + " x " + std::to_string(size.height) + " px";
}

// Local scale (px per mm) at the centre of `region`.
double pxPerMm(const CameraModel& cam, cv::Rect region) {
  return cam.mapping.pxPerMetreAt({region.x + region.width / 2.0, region.y + region.height / 2.0}) *
         units::mm;
}

CameraModel cameraFrom(const CameraOptions& c) {
  CameraModel cam = c.manifest.empty() ? CameraModel{} : cameraFromManifest(c.manifest);
  if (c.px_per_mm) {
    // Beyond these the plane mapping degenerates (1 km to 1 nm per pixel).
    requireNumber(*c.px_per_mm, "--scale", Range::closed(1e-6, 1e6), "px per mm");
    cam.mapping = PlaneMapping::fromScale(*c.px_per_mm / units::mm);
  }
  if (!c.roi.empty()) {
    if (c.roi[2] <= 0 || c.roi[3] <= 0)
      GT_INPUT_ERROR((InputLocation{"", 0, 0, "--roi"}), "width and height must be positive");
    cam.roi = cv::Rect(c.roi[0], c.roi[1], c.roi[2], c.roi[3]);
  }
  if (c.base_row) cam.base_row = *c.base_row;  // checked against the image by requireInImage
  if (c.fps) {
    requireNumber(*c.fps, "--fps", Range::positive(), "frames per second");
    cam.fps = *c.fps;
  }
  return cam;
}

// The options that refer to the image: --base-row must be one of its rows, --roi inside it.
void requireInImage(const CameraOptions& c, cv::Size size) {
  if (c.base_row)
    requireNumber(*c.base_row, "--base-row", Range::closed(0, size.height - 1),
                  "a row of the " + sizeText(size) + " image");
  if (!c.roi.empty()) {  // four values, width and height positive (cameraFrom)
    const std::string image = "the " + sizeText(size) + " image";
    requireNumber(c.roi[0], "--roi", Range::closed(0, size.width - 1), "X: a column of " + image);
    requireNumber(c.roi[1], "--roi", Range::closed(0, size.height - 1), "Y: a row of " + image);
    requireNumber(c.roi[2], "--roi", Range::closed(1, size.width - c.roi[0]),
                  "W, px: the region must end inside " + image);
    requireNumber(c.roi[3], "--roi", Range::closed(1, size.height - c.roi[1]),
                  "H, px: the region must end inside " + image);
  }
}

// --grid-mm: no finer than half a pixel (the top edge has a point per pixel column; below 0.4 px
// the cells between them stay empty and read as gaps in the material) and no coarser than a
// tenth of the region measured.
void requireGridStep(double grid_mm, const CameraModel& cam, cv::Size size) {
  const cv::Rect region = cam.roi.value_or(cv::Rect({0, 0}, size));
  const double pixel_mm = 1 / pxPerMm(cam, region);
  const double coarsest = std::max(pixel_mm, region.width * pixel_mm / 10);
  const double slack = 1e-9;  // the local scale carries rounding: 2 px/mm is 1.9999999999999982
  requireNumber(grid_mm, "--grid-mm",
                Range::closed(pixel_mm / 2 * (1 - slack), coarsest * (1 + slack)),
                "mm: from half a pixel to a tenth of the " + std::to_string(region.width) +
                    " px wide region measured");
}

// The measurement options; `cam` has its scale, `size` is the image's.
PileImageOptions measurementFrom(const SegmentOptions& s, bool have_background,
                                 const CameraModel& cam, cv::Size size) {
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
  requireNumber(s.window[0], "--window", Range::rightOpen(0, 1),
                "LOW, a fraction of the pile height");
  requireNumber(s.window[1], "--window", Range::leftOpen(s.window[0], 1),
                "HIGH, a fraction of the pile height above LOW");
  o.window = {s.window[0], s.window[1]};
  requireGridStep(s.grid_mm, cam, size);
  o.grid_step = s.grid_mm * units::mm;
  return o;
}

// The smallest image measured (px a side): a pile's flanks, a drum's disk of radius 10 px.
constexpr int kMinImageSide = 32;

// Loads, checks against the manifest's resolution and undistorts one image.
cv::Mat prepareImage(const std::string& path, const CameraModel& cam) {
  cv::Mat img = loadImage(path);
  if (cam.resolution) requireImageSize(img, *cam.resolution, path);
  if (img.cols < kMinImageSide || img.rows < kMinImageSide)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "the image is " + sizeText(img.size()) +
                                                        ": too small to measure (at least " +
                                                        std::to_string(kMinImageSide) + " x " +
                                                        std::to_string(kMinImageSide) + " px)");
  return undistortIfNeeded(cam, img);
}

// An output file's folder must exist (it is not created: a mistyped path would scatter files).
void requireOutputFolder(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  namespace fs = std::filesystem;
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec))
    GT_INPUT_ERROR((InputLocation{path, 0, 0, option}),
                   "the folder " + parent.string() +
                       (fs::exists(parent, ec) ? " is not a folder" : " does not exist") +
                       ": create it first, or give another path");
  if (fs::is_directory(path, ec))
    GT_INPUT_ERROR((InputLocation{path, 0, 0, option}), "is a folder; give a file name");
}

void requireOutputFolders(const OutputOptions& o) {
  requireOutputFolder(o.table, "--output");
  requireOutputFolder(o.overlay, "--overlay");
  requireOutputFolder(o.json, "--json");
}

void emit(nlohmann::json j, const OutputOptions& o) {
  tidyNumbers(j);
  const std::string text = j.dump(2) + "\n";
  if (!o.json.empty()) writeFileAtomically(o.json, text);
  std::cout << text;
}

// --- profile -------------------------------------------------------------------------------

struct ProfileArgs {
  std::vector<std::string> images;       // IMAGE, or DIR_OR_GLOB ... (a batch)
  std::optional<double> fill_height_mm;  // --fill-height-mm (column_failed)
  CameraOptions camera;
  SegmentOptions segment;
  OutputOptions out;
};

// One photo's observables as JSON (and its table and overlay when `out` names them).
nlohmann::json measureProfile(const ProfileArgs& a, const std::string& photo,
                              const OutputOptions& out) {
  CameraModel cam = cameraFrom(a.camera);
  const cv::Mat image = prepareImage(photo, cam);
  const cv::Mat background =
      a.segment.background.empty() ? cv::Mat() : prepareImage(a.segment.background, cam);
  if (!background.empty() && background.size() != image.size())
    GT_INPUT_ERROR((InputLocation{a.segment.background, 0, 0, "--background"}),
                   "background frame and image differ in size");
  requireInImage(a.camera, image.size());
  resolveScale(cam, image);
  const PileImageResult r = measurePileImage(
      image, background, cam, measurementFrom(a.segment, !background.empty(), cam, image.size()));
  if (!out.table.empty()) writeFileAtomically(out.table, profileCsv(r.profile));
  if (!out.overlay.empty())
    writeImageAtomically(out.overlay, drawPileOverlay(image, r, cam.mapping));
  nlohmann::json j = pileObservablesJson(r.observables, r.profile);
  j["base"] = baseJson(r.base, r.axis_base_px.x);
  // observables.md: the column failed when the pile is lower than 90 % of the fill height.
  const double fill = fillHeight(a.fill_height_mm, a.camera.manifest);
  j["column_failed"] =
      fill > 0 ? nlohmann::json(r.observables.pile_height < 0.9 * fill) : nlohmann::json(nullptr);
  j["source"] = {{"image", photo}, {"px_per_mm", pxPerMm(cam, cv::Rect({0, 0}, image.size()))}};
  tidyNumbers(j);
  return j;
}

// A folder, a pattern or several photos: -o is the output folder (docs/vision.md, "Batches").
void runProfileBatch(const ProfileArgs& a) {
  if (a.out.table.empty())
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "--output"}),
                   "measuring several photos needs -o OUT_DIR, the folder for each photo's JSON "
                   "and overlay and the summary.csv");
  if (!a.out.overlay.empty() || !a.out.json.empty())
    GT_INPUT_ERROR((InputLocation{"", 0, 0, a.out.overlay.empty() ? "--json" : "--overlay"}),
                   "in a batch each photo's JSON and overlay go into -o OUT_DIR; leave it out");
  const std::vector<std::string> photos = batchPhotos(a.images);
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a.out.table, ec) && !fs::is_directory(a.out.table, ec))
    GT_INPUT_ERROR((InputLocation{a.out.table, 0, 0, "--output"}),
                   "is a file; in a batch -o names the output folder");
  fs::create_directories(a.out.table, ec);
  if (ec)
    GT_INPUT_ERROR((InputLocation{a.out.table, 0, 0, "--output"}),
                   "cannot create the output folder: " + ec.message());
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);  // one photo per core instead
  int refused = 0;
  try {
    refused = runBatch(photos, a.out.table, [&](const std::string& photo, const BatchOutputs& o) {
      OutputOptions one;
      one.overlay = o.overlay;
      return measureProfile(a, photo, one);
    });
  } catch (...) {
    cv::setNumThreads(threads);
    throw;
  }
  cv::setNumThreads(threads);
  nlohmann::json j = {{"photos", photos.size()},
                      {"measured", photos.size() - refused},
                      {"refused", refused},
                      {"summary_csv", (fs::path(a.out.table) / "summary.csv").string()}};
  std::cout << j.dump(2) << "\n";
  if (refused > 0)
    GT_INPUT_ERROR((InputLocation{a.out.table, 0, 0, ""}),
                   std::to_string(refused) + " of " + std::to_string(photos.size()) +
                       " photos were not measured; summary.csv says why for each");
}

void runProfile(const ProfileArgs& a) {
  if (isBatch(a.images)) return runProfileBatch(a);
  requireOutputFolders(a.out);
  emit(measureProfile(a, a.images.front(), a.out), a.out);
}

// --- video ---------------------------------------------------------------------------------

struct VideoArgs {
  std::string source;
  CameraOptions camera;
  SegmentOptions segment;
  OutputOptions out;
  std::string mode = "pile";
  int every = 1;
  std::optional<int> first_index;  // --first-index (default: found)
};

// The first frame of the recording (its size, and a scale target measured in the frames).
cv::Mat firstFrame(const VideoArgs& a) {
  FrameSource src(a.source, a.first_index);
  std::optional<cv::Mat> first = src.next();
  if (!first) GT_INPUT_ERROR((InputLocation{a.source, 0, 0, ""}), "the recording has no frames");
  return *first;
}

void runVideo(const VideoArgs& a) {
  requireOutputFolders(a.out);
  CameraModel cam = cameraFrom(a.camera);
  const cv::Mat first = firstFrame(a);
  requireInImage(a.camera, first.size());
  FrameSource src(a.source, a.first_index);
  const cv::Mat background =
      a.segment.background.empty() ? cv::Mat() : loadImage(a.segment.background);
  VideoOptions o;
  o.mode = a.mode == "onset"    ? VideoMode::onset
           : a.mode == "hopper" ? VideoMode::hopper
                                : VideoMode::pile;
  o.every = a.every;
  if (o.mode != VideoMode::onset) {
    resolveScale(cam, first);  // a scale target in the frames
    o.measurement = measurementFrom(a.segment, !background.empty(), cam, first.size());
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
    FrameSource again(a.source, a.first_index);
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
  std::optional<double> radius;      // --radius R (px), with --centre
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

// The smallest drum radius measured (px): its disk must hold enough pixels for the two phases.
constexpr double kMinDrumRadius = 10;

// The drum circle of --centre and --radius, which must lie inside the image.
DrumCircle givenCircle(const DrumArgs& a, cv::Size size) {
  const double u = a.centre[0], v = a.centre[1];
  const std::string image = "the " + sizeText(size) + " image";
  requireNumber(u, "--centre", Range::closed(0, size.width - 1), "U: a column of " + image);
  requireNumber(v, "--centre", Range::closed(0, size.height - 1), "V: a row of " + image);
  const double room = std::min({u, v, size.width - 1 - u, size.height - 1 - v});
  requireNumber(*a.radius, "--radius", Range::closed(kMinDrumRadius, room),
                "px: the circle about --centre must lie inside " + image);
  return {{u, v}, *a.radius};
}

// The strongest circle with a radius in --radius-range (default: 20 % to 50 % of the image's
// smaller side, the largest circle inside it).
DrumCircle foundCircle(const DrumArgs& a, const cv::Mat& image) {
  const double largest = 0.5 * std::min(image.cols, image.rows);
  const std::vector<double> range =
      a.radius_range.empty() ? std::vector<double>{0.4 * largest, largest} : a.radius_range;
  const std::string most = " to half the smaller side of the " + sizeText(image.size()) + " image";
  requireNumber(range[0], "--radius-range", Range::closed(kMinDrumRadius, largest),
                "MIN, px: " + std::to_string(int(kMinDrumRadius)) + most);
  requireNumber(range[1], "--radius-range", Range::closed(range[0], largest),
                "MAX, px: MIN" + most);
  try {
    return findDrumCircle(image, range[0], range[1]);
  } catch (const InputError& e) {
    if (e.location().key != "--drum-radius") throw;  // vision's name for this option
    GT_INPUT_ERROR((InputLocation{"", 0, 0, "--radius-range"}),
                   e.detail() + "; give another --radius-range, or --centre U V and --radius R");
  }
}

// The circle found must be a drum's wall: an edge all round it (a pile photo's strongest circle
// is not). Not asked of a circle the user gives.
void refuseNoDrumWall(const cv::Mat& image, const DrumCircle& c) {
  const double support = circleEdgeSupport(image, c.centre, c.radius);
  if (support >= kMinDrumWallSupport) return;
  GT_INPUT_ERROR((InputLocation{"", 0, 0, ""}),
                 "no drum in the image: the strongest circle found (radius " +
                     std::to_string(int(c.radius)) + " px) has an edge along " +
                     std::to_string(int(100 * support)) +
                     " % of its length, a drum's wall one all round (a pile or hopper photo? use "
                     "`graintwin vision profile` or `hopper`; or give --centre U V --radius R)");
}

void runDrum(const DrumArgs& a) {
  requireOutputFolders(a.out);
  CameraModel cam = cameraFrom(a.camera);
  const bool recording =
      a.source.find('%') != std::string::npos ||
      !(a.source.ends_with(".png") || a.source.ends_with(".jpg") || a.source.ends_with(".jpeg") ||
        a.source.ends_with(".tif") || a.source.ends_with(".tiff") || a.source.ends_with(".bmp"));
  int frames = 1;
  const cv::Mat image = recording ? drumImage(a.source, cam, frames) : prepareImage(a.source, cam);
  requireInImage(a.camera, image.size());
  resolveScale(cam, image);
  const DrumCircle circle = a.centre.empty() ? foundCircle(a, image) : givenCircle(a, image.size());
  if (a.centre.empty()) refuseNoDrumWall(image, circle);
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
  requireOutputFolders(a.out);
  CameraModel cam = cameraFrom(a.camera);
  const cv::Mat image = prepareImage(a.images.front(), cam);
  const cv::Mat background =
      a.segment.background.empty() ? cv::Mat() : prepareImage(a.segment.background, cam);
  requireInImage(a.camera, image.size());
  resolveScale(cam, image);
  const HopperImageResult r = measureHopperImage(
      image, background, cam, measurementFrom(a.segment, !background.empty(), cam, image.size()));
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
  p->add_option("IMAGE", profile->images,
                "side-view photo of the pile; or folders, patterns (\"photos/*.png\") or several "
                "photos, measured together into -o OUT_DIR")
      ->required();
  addCameraOptions(*p, profile->camera);
  addSegmentOptions(*p, profile->segment);
  addOutputOptions(*p, profile->out,
                   "profile table x_mm,h_mm (CSV); for several photos the output folder");
  p->add_option("--fill-height-mm", profile->fill_height_mm,
                "fill height of the column (default: the manifest's [rig.fill] height_mm of a "
                "slump rig), for column_failed");
  p->callback([profile] { runProfile(*profile); });

  auto video = std::make_shared<VideoArgs>();
  auto* v =
      vision->add_subcommand("video", "per-frame observables and the release frame of a recording");
  v->add_option("VIDEO_OR_PATTERN", video->source,
                "video file or numbered images (frames/f_%04d.png)")
      ->required();
  addCameraOptions(*v, video->camera);
  v->add_option("--fps", video->camera.fps,
                "frame rate (overrides the manifest and the container)");
  addSegmentOptions(*v, video->segment);
  addOutputOptions(*v, video->out, "time series, one row per frame (CSV)");
  v->add_option("--mode", video->mode, "pile (default), hopper or onset (event only)")
      ->check(CLI::IsMember({"pile", "hopper", "onset"}));
  v->add_option("--every", video->every, "measure every N-th frame (the event uses all)")
      ->check(CLI::PositiveNumber);
  v->add_option("--first-index", video->first_index,
                "first index of an image sequence (default: found)")
      ->check(CLI::NonNegativeNumber);
  v->callback([video] { runVideo(*video); });

  auto drum = std::make_shared<DrumArgs>();
  auto* d = vision->add_subcommand("drum", "free surface and dynamic angle in a rotating drum");
  d->add_option("IMAGE", drum->source, "an image, or a video / numbered images to time-average")
      ->required();
  addCameraOptions(*d, drum->camera);
  addOutputOptions(*d, drum->out, "free surface x_mm,h_mm in the drum's frame (CSV)");
  auto* centre =
      d->add_option("--centre", drum->centre, "drum centre U V in px (default: found by Hough)")
          ->expected(2);
  auto* radius = d->add_option("--radius", drum->radius, "drum inner radius in px (with --centre)");
  centre->needs(radius);
  radius->needs(centre);
  d->add_option("--radius-range", drum->radius_range,
                "search radii MIN MAX in px (default: 20 % to 50 % of the smaller image side)")
      ->expected(2)
      ->excludes(centre);
  d->add_flag("--material-brighter", drum->material_brighter,
              "the material is brighter than the empty drum");
  d->callback([drum] { runDrum(*drum); });

  auto hopper = std::make_shared<ProfileArgs>();
  auto* h = vision->add_subcommand("hopper",
                                   "drained angle and free surface inside a flat-bottomed hopper");
  h->add_option("IMAGE", hopper->images, "photo of the hopper (region of interest: its interior)")
      ->required()
      ->expected(1);
  addCameraOptions(*h, hopper->camera);
  addSegmentOptions(*h, hopper->segment);
  addOutputOptions(*h, hopper->out, "surface table x_mm,h_mm (CSV)");
  h->callback([hopper] { runHopper(*hopper); });
}

}  // namespace graintwin::app
