#include "graintwin/twin/experiment_source.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include <opencv2/imgproc.hpp>

#include "background_frame.h"
#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/ingest/experiment.h"
#include "graintwin/ingest/frames.h"
#include "graintwin/vision/camera_config.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/scale_targets.h"
#include "graintwin/vision/undistorter.h"

namespace graintwin::twin {

namespace fs = std::filesystem;

namespace {

bool isRecordPath(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".h5" || ext == ".hdf5";
}

// The folder a record was ingested from, where it is now: the first candidate holding a
// manifest (else the path as stored, for messages). `tried` gets the candidates.
std::string recordFolder(const ingest::ExperimentRecord& r, const std::string& record_path,
                         std::vector<std::string>& tried) {
  tried = recordFolderCandidates(r, record_path);
  for (const auto& folder : tried) {
    std::error_code error;
    if (fs::is_regular_file(fs::path(folder) / ingest::kManifestFileName, error)) return folder;
  }
  return r.source_directory;
}

// ingest's frame checks for the twin: a folder's frames decoded (buildRecord has checked their
// numbering), a record's numbering and pixels; the declared-missing frames as a warning.
void checkFrames(ExperimentSource& e) {
  const ingest::ExperimentManifest& m = e.record.manifest;
  const ingest::FramesRecord& f = e.record.frames;
  if (e.from_record)
    ingest::checkRecordFrames(e.record, e.path);
  else
    ingest::checkFrameImages(e.folder, f.files, m.camera.width_px, m.camera.height_px);
  const std::string missing =
      ingest::missingFramesWarning(f.pattern, {f.first_number, f.numbers, f.missing});
  if (!missing.empty()) e.warnings.push_back(missing);
}

// `need_fps`: false for a drum's averaged image (no frame times).
vision::CameraModel cameraOf(const ExperimentSource& e, bool need_fps = true) {
  const ingest::ExperimentManifest& m = e.record.manifest;
  if (!m.camera.present)
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "camera"}),
                   "the twin needs a [camera] table (frame rate, resolution, scale)");
  const ConfigTable root = ConfigTable::fromString(m.text, m.source);
  vision::CameraModel cam = vision::cameraFromConfig(root.table("camera"), e.folder);
  if (need_fps && cam.fps <= 0)
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "camera.fps"}), "the twin needs the frame rate");
  return cam;
}

// The mean of every frame, 8-bit BGR (the camera's time average).
cv::Mat averageFrames(const ExperimentSource& e) {
  cv::Mat sum;
  for (size_t k = 0; k < e.frameCount(); ++k) {
    cv::Mat f;
    e.frame(k).convertTo(f, CV_32FC3);
    if (sum.empty())
      sum = f;
    else
      sum += f;
  }
  cv::Mat avg;
  sum.convertTo(avg, CV_8UC3, 1.0 / double(e.frameCount()));
  return avg;
}

// A drum recording: its time-averaged image (files.averaged_image, else the frames' mean).
void openDrum(ExperimentSource& e) {
  const ingest::ExperimentManifest& m = e.record.manifest;
  const std::string& file = m.files.averaged_image;
  if (file.empty() && !e.record.frames.present)
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "files.averaged_image"}),
                   "a drum recording needs files.averaged_image or files.frames");
  e.camera = cameraOf(e, e.record.frames.present);
  if (!file.empty()) {
    const fs::path p = fs::path(e.folder) / file;
    if (!fs::is_regular_file(p))
      GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "files.averaged_image"}),
                     "no such image: " + p.string());
    e.drum_image = vision::undistortIfNeeded(e.camera, vision::loadImage(p.string()));
    if (e.camera.resolution) vision::requireImageSize(e.drum_image, *e.camera.resolution, file);
    e.drum_image_name = file;
  } else {
    checkFrames(e);
    e.drum_image = averageFrames(e);
    e.drum_image_name = "mean of " + std::to_string(e.frameCount()) + " frames";
  }
  if (!e.camera.mapping.valid()) vision::resolveScale(e.camera, e.drum_image);
}

}  // namespace

bool isExperiment(const std::string& path) {
  if (fs::is_directory(path))
    return fs::is_regular_file(fs::path(path) / ingest::kManifestFileName);
  return fs::is_regular_file(path) && isRecordPath(path);
}

ExperimentSource openExperiment(const std::string& path) {
  ExperimentSource e;
  std::vector<std::string> folders_tried;
  e.path = path;
  if (fs::is_directory(path)) {
    e.folder = path;
    e.record = ingest::buildRecord(path);
  } else if (fs::is_regular_file(path) && isRecordPath(path)) {
    e.from_record = true;
    e.record = ingest::readRecord(path);
    e.folder = recordFolder(e.record, path, folders_tried);
  } else {
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}),
                   "expected an experiment folder holding manifest.toml or an .h5 record "
                   "written by graintwin ingest");
  }
  const auto type = e.record.manifest.rig.type;
  if (type == ingest::RigType::rotating_drum) {
    openDrum(e);
    return e;
  }
  if (type != ingest::RigType::slump && type != ingest::RigType::hopper)
    GT_INPUT_ERROR((InputLocation{e.record.manifest.source, 0, 0, "rig.type"}),
                   "the twin runs slump, hopper and drum recordings (rig type '" +
                       ingest::rigTypeName(type) + "' is not supported yet)");
  if (type == ingest::RigType::hopper && !e.record.frames.present) return e;  // load cell only
  if (!e.record.frames.present)
    GT_INPUT_ERROR((InputLocation{e.record.manifest.source, 0, 0, "files.frames"}),
                   "the twin needs camera frames (files.frames)");
  if (e.record.frames.video)
    GT_INPUT_ERROR((InputLocation{e.record.manifest.source, 0, 0, "files.video"}),
                   "the twin reads image sequences (files.frames), not video files");
  if (e.from_record && !e.record.frames.pixels_embedded)
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "/frames/pixels"}),
                   "the record holds no frame pixels (ingest with record.embed_frames = true)");
  checkFrames(e);
  e.camera = cameraOf(e);
  BackgroundFrame background = findBackground(e, folders_tried);
  e.background = background.image;
  e.segmentation = background.segmentation;
  if (background.warning) e.warnings.push_back(*background.warning);
  if (!e.camera.mapping.valid() && e.frameCount() > 0) vision::resolveScale(e.camera, e.frame(0));
  return e;
}

size_t ExperimentSource::frameCount() const {
  if (from_record && !record.frames.pixel_shape.empty()) return record.frames.pixel_shape[0];
  return record.frames.files.size();
}

double ExperimentSource::frameTime(size_t index) const {
  const auto& f = record.frames;
  const double offset =
      index < f.numbers.size() ? double(f.numbers[index] - f.first_number) : double(index);
  return offset / camera.fps;
}

std::optional<size_t> ExperimentSource::frameIndexAt(long long offset) const {
  const auto& numbers = record.frames.numbers;
  if (numbers.empty())
    return offset >= 0 && size_t(offset) < frameCount() ? std::optional<size_t>(offset)
                                                        : std::nullopt;
  const auto it =
      std::lower_bound(numbers.begin(), numbers.end(), record.frames.first_number + offset);
  if (it == numbers.end() || *it != record.frames.first_number + offset) return std::nullopt;
  return static_cast<size_t>(it - numbers.begin());
}

std::string ExperimentSource::frameName(size_t index) const {
  if (index < record.frames.files.size()) return record.frames.files[index];
  return "record frame " + std::to_string(index);
}

cv::Mat ExperimentSource::frame(size_t index) const {
  if (index >= frameCount())
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "files.frames"}),
                   "frame " + std::to_string(index) + " is not in the recording (" +
                       std::to_string(frameCount()) + " frames)");
  cv::Mat img;
  if (from_record) {
    const auto& shape = record.frames.pixel_shape;
    if (shape.size() != 4)
      GT_INPUT_ERROR((InputLocation{path, 0, 0, "/frames/pixels"}),
                     "expected frames x height x width x channels pixels");
    std::vector<std::uint8_t> px = ingest::readEmbeddedFrame(path, index);
    const int type = shape[3] == 1 ? CV_8UC1 : shape[3] == 4 ? CV_8UC4 : CV_8UC3;
    const cv::Mat view(static_cast<int>(shape[1]), static_cast<int>(shape[2]), type, px.data());
    if (shape[3] == 1)
      cv::cvtColor(view, img, cv::COLOR_GRAY2BGR);
    else if (shape[3] == 4)
      cv::cvtColor(view, img, cv::COLOR_BGRA2BGR);
    else
      img = view.clone();
  } else {
    img = vision::loadImage((fs::path(folder) / record.frames.files[index]).string());
  }
  if (camera.resolution) vision::requireImageSize(img, *camera.resolution, frameName(index));
  return vision::undistortIfNeeded(camera, img);
}

}  // namespace graintwin::twin
