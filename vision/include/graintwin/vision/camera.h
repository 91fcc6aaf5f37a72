// What graintwin knows about the camera that took a recording: frame rate, frame size, lens
// intrinsics, the region of interest and the pixel-to-plane mapping (scale).
#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "graintwin/vision/plane_mapping.h"

namespace graintwin::vision {

// Pinhole intrinsics with OpenCV's distortion model (k1, k2, p1, p2[, k3, ...]).
struct Intrinsics {
  cv::Matx33d camera_matrix = cv::Matx33d::eye();  // px: fx, fy, cx, cy
  std::vector<double> distortion;                  // -, OpenCV order k1 k2 p1 p2 k3 ...
};

// How to obtain the scale when the manifest does not give it as a number.
struct ScaleTarget {
  enum class Kind { none, checkerboard, aruco, reference };
  Kind kind = Kind::none;  // which target (none: the scale is given as a number)
  cv::Size inner_corners;  // checkerboard: inner corners per row and column
  double square_size = 0;  // m, checkerboard square side
  std::string aruco_dictionary = "DICT_4X4_50";  // aruco: OpenCV predefined dictionary name
  double marker_size = 0;                        // m, aruco marker side
  double reference_width = 0;  // m, reference: true width of the object (e.g. base pipe O.D.)
  cv::Rect reference_band;     // px, reference: band of the image crossing the object
  std::string image;           // path of a separate calibration image ("" = the frame itself)
};

struct CameraModel {
  double fps = 0;                        // 1/s, frame rate (0 = unknown)
  std::optional<cv::Size> resolution;    // px, expected frame size (width, height)
  std::optional<Intrinsics> intrinsics;  // lens model; frames are undistorted when present
  std::optional<cv::Rect> roi;           // px, region of interest in the (undistorted) frame
  std::optional<double> base_row;        // px, image row of the base (auto-detected when absent)
  PlaneMapping mapping;                  // pixel -> plane metres; invalid until a scale is known
  ScaleTarget scale_target;              // where to measure the scale from, if not given
};

}  // namespace graintwin::vision
