// The support a pile stands on, found from the silhouette alone (docs/vision.md, "The base"):
// a base plate or board segmented with the pile (the silhouette widens at once where the plate
// begins: "width_jump"), a base pipe or pedestal (the flanks end where the silhouette's sides
// turn vertical: "flank_end"), or the pile's own foot on a base that is not segmented ("toes").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/vision/segmentation.h"
#include "graintwin/vision/top_edge.h"

namespace graintwin::vision {

enum class BaseMethod { given, width_jump, flank_end, toes };

// "given", "width_jump", "flank_end" or "toes" (the JSON's base.method).
const char* baseMethodName(BaseMethod method);

struct BaseEstimate {
  cv::Point2d left_px, right_px;  // px, the base line through the pile's two toes
  BaseMethod method = BaseMethod::toes;
  double confidence = 0;           // -, 0 (a guess) to 1 (clear); below 0.5 nothing is measured
  std::string doubt;               // why the confidence is below 1 ("" when it is 1)
  std::vector<std::string> notes;  // what the image shows besides (a roll, a short plate edge)

  // Image row of the base line at column `u` (px).
  double rowAt(double u) const;
};

struct BaseDetectionOptions {
  double toe_fraction = 0.12;   // -, outer fraction of the pile's width where toes are looked for
  double min_confidence = 0.5;  // -, below it the base counts as not found
  double max_roll = 8 * 0.017453292519943295;  // rad, a steeper base line is not believed
};

// Finds the base under the largest region of `s` (mask filled, regions set) inside `roi`.
// `top` and `bottom` are the region's sub-pixel top and bottom edges (top_edge.h). Throws
// InputError naming the kind of image when the region is no pile seen from the side (no sloping
// flank on a side: an empty rig; cut by the top of the frame or a side).
BaseEstimate detectBase(const Segmentation& s, const std::vector<EdgePoint>& top,
                        const std::vector<EdgePoint>& bottom, const cv::Rect& roi,
                        const BaseDetectionOptions& options = {});

// The columns of `top` between the two toes of `base` (the pile's own surface; the plate's top
// beside it is no part of the profile). Toes found on the silhouette, and a base given, keep
// every point. `roi` is the region measured.
std::vector<EdgePoint> pileColumns(const std::vector<EdgePoint>& top, const BaseEstimate& base,
                                   const cv::Rect& roi);

}  // namespace graintwin::vision
