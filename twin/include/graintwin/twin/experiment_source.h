// The lab side of a twin run: an experiment folder (manifest.toml and the files it names, read
// through ingest's buildRecord) or an HDF5 experiment record written by `graintwin ingest`
// (frames from its embedded pixels), with the camera model of the manifest's [camera] table.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/ingest/record.h"
#include "graintwin/vision/camera.h"

namespace graintwin::twin {

// How a side's pile images are segmented, for metrics.json and the report.
struct Segmentation {
  std::string method;  // "background subtraction with <file>" or "Otsu threshold"; "" = no images
  std::string reason;  // why that one, e.g. "background.png beside the frames"
};

struct ExperimentSource {
  std::string path;                 // folder or .h5 as given
  std::string folder;               // folder the manifest's relative paths refer to
  bool from_record = false;         // read from an HDF5 record (frames from its pixels)
  ingest::ExperimentRecord record;  // the ingested or read record
  vision::CameraModel camera;       // the manifest's [camera] (scale resolved when possible)
  cv::Mat background;  // px, BGR: the empty rig, background.png beside the frames (for a record:
                       //   beside the frames of the folder it was ingested from); empty if none
  cv::Mat drum_image;           // px, BGR: a drum's time-averaged image (files.averaged_image or
                                //   the frames' mean); empty for the other rigs
  std::string drum_image_name;  // where it came from, for captions
  Segmentation segmentation;          // what the recording's pile images get, and why
  std::vector<std::string> warnings;  // about the recording: missing frames, a lost background

  size_t frameCount() const;
  // Frame `index` (0-based in the sequence), 8-bit BGR, undistorted, checked against the
  // camera's resolution. Throws InputError naming the file (or record) when unreadable.
  cv::Mat frame(size_t index) const;
  // s on the recording's clock: (frame number - first frame number) / fps, so that frames
  // after a declared gap (files.missing_frames) keep their times.
  double frameTime(size_t index) const;
  // The index of the frame taken `offset` frame periods after the first; none when that frame
  // is missing or outside the recording.
  std::optional<size_t> frameIndexAt(long long offset) const;
  // Name of frame `index` for captions ("frames/frame_0007.png", "record frame 7").
  std::string frameName(size_t index) const;
};

// Opens a folder (manifest.toml inside) or a .h5 record. Throws InputError naming the file,
// line and key for a bad manifest, missing files, a record without embedded frames, or a
// camera table the twin cannot use (no frame rate). The frames get ingest's checks (frames.h:
// every frame decodes, no undeclared gap, the stated count), for folders and records alike.
// A record's recording folder (for the background frame and the material file) is looked for
// at its absolute path, relative to the record, then as given at ingest.
ExperimentSource openExperiment(const std::string& path);

// True when `path` names an experiment (a folder with manifest.toml, or an .h5 file).
bool isExperiment(const std::string& path);

}  // namespace graintwin::twin
