#include "graintwin/twin/experiment_source.h"

#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/ingest/experiment.h"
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

// The empty rig next to the frames: <frames folder>/background.png (docs/twin.md); for a record,
// in the recording folder it was ingested from, when that is still there.
cv::Mat findBackground(const ExperimentSource& e) {
  if (e.record.manifest.files.frames.empty()) return {};
  const fs::path dir = fs::path(e.folder) / fs::path(e.record.manifest.files.frames).parent_path();
  const fs::path bg = dir / "background.png";
  if (!fs::is_regular_file(bg)) return {};
  cv::Mat img = vision::loadImage(bg.string());
  if (e.camera.resolution) vision::requireImageSize(img, *e.camera.resolution, bg.string());
  return vision::undistortIfNeeded(e.camera, img);
}

vision::CameraModel cameraOf(const ExperimentSource& e) {
  const ingest::ExperimentManifest& m = e.record.manifest;
  if (!m.camera.present)
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "camera"}),
                   "the twin needs a [camera] table (frame rate, resolution, scale)");
  const ConfigTable root = ConfigTable::fromString(m.text, m.source);
  vision::CameraModel cam = vision::cameraFromConfig(root.table("camera"), e.folder);
  if (cam.fps <= 0)
    GT_INPUT_ERROR((InputLocation{m.source, 0, 0, "camera.fps"}), "the twin needs the frame rate");
  return cam;
}

}  // namespace

bool isExperiment(const std::string& path) {
  if (fs::is_directory(path))
    return fs::is_regular_file(fs::path(path) / ingest::kManifestFileName);
  return fs::is_regular_file(path) && isRecordPath(path);
}

ExperimentSource openExperiment(const std::string& path) {
  ExperimentSource e;
  e.path = path;
  if (fs::is_directory(path)) {
    e.folder = path;
    e.record = ingest::buildRecord(path);
  } else if (fs::is_regular_file(path) && isRecordPath(path)) {
    e.from_record = true;
    e.record = ingest::readRecord(path);
    e.folder = e.record.source_directory;
  } else {
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}),
                   "expected an experiment folder holding manifest.toml or an .h5 record "
                   "written by graintwin ingest");
  }
  const auto type = e.record.manifest.rig.type;
  if (type != ingest::RigType::slump && type != ingest::RigType::hopper)
    GT_INPUT_ERROR((InputLocation{e.record.manifest.source, 0, 0, "rig.type"}),
                   "the twin runs slump and hopper recordings (rig type '" +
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
  e.camera = cameraOf(e);
  e.background = findBackground(e);
  if (!e.camera.mapping.valid() && e.frameCount() > 0) vision::resolveScale(e.camera, e.frame(0));
  return e;
}

size_t ExperimentSource::frameCount() const {
  if (from_record && !record.frames.pixel_shape.empty()) return record.frames.pixel_shape[0];
  return record.frames.files.size();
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
