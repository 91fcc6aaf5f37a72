// The empty-rig frame of a recording (background.png beside the frames, docs/twin.md) and the
// segmentation it decides: background subtraction when found, the Otsu threshold otherwise,
// with the reason, and a warning when the recording had one that can no longer be found.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/twin/experiment_source.h"

namespace graintwin::twin {

struct BackgroundFrame {
  cv::Mat image;                       // px, BGR, undistorted; empty when none
  Segmentation segmentation;           // what the pile images get, and why
  std::optional<std::string> warning;  // a fallback the user must hear of
};

// The folders where a record's recording may be now, in the order tried: the absolute path
// stored at ingest, the path relative to the record file's folder, the path as given at
// ingest (relative to the current directory, then to the record's folder). No duplicates.
std::vector<std::string> recordFolderCandidates(const ingest::ExperimentRecord& record,
                                                const std::string& record_path);

// The background of `experiment` (its folder, camera and record already set): for a folder,
// background.png beside the frames; for a record, the one listed among its inputs (role
// "background", its SHA-256 checked) in experiment.folder, or, for records from before that
// list, whatever is there.
BackgroundFrame findBackground(const ExperimentSource& experiment,
                               const std::vector<std::string>& folders_tried);

}  // namespace graintwin::twin
