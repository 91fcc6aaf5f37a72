// The lab side of a twin run: an experiment folder (manifest.toml and the files it names, read
// through ingest's buildRecord) or an HDF5 experiment record written by `graintwin ingest`
// (frames from its embedded pixels), with the camera model of the manifest's [camera] table.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/ingest/record.h"
#include "graintwin/vision/camera.h"

namespace graintwin::twin {

struct ExperimentSource {
  std::string path;                 // folder or .h5 as given
  std::string folder;               // folder the manifest's relative paths refer to
  bool from_record = false;         // read from an HDF5 record (frames from its pixels)
  ingest::ExperimentRecord record;  // the ingested or read record
  vision::CameraModel camera;       // the manifest's [camera] (scale resolved when possible)
  cv::Mat background;  // px, BGR: the empty rig, background.png beside the frames (for a record:
                       //   beside the frames of the folder it was ingested from); empty if none

  size_t frameCount() const;
  // Frame `index` (0-based in the sequence), 8-bit BGR, undistorted, checked against the
  // camera's resolution. Throws InputError naming the file (or record) when unreadable.
  cv::Mat frame(size_t index) const;
  // Name of frame `index` for captions ("frames/frame_0007.png", "record frame 7").
  std::string frameName(size_t index) const;
};

// Opens a folder (manifest.toml inside) or a .h5 record. Throws InputError naming the file,
// line and key for a bad manifest, missing files, a record without embedded frames, or a
// camera table the twin cannot use (no frame rate).
ExperimentSource openExperiment(const std::string& path);

// True when `path` names an experiment (a folder with manifest.toml, or an .h5 file).
bool isExperiment(const std::string& path);

}  // namespace graintwin::twin
