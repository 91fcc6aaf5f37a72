// Material against background: a binary mask and a soft "material fraction" image whose 0.5
// level is the edge (used for sub-pixel profiles).
#pragma once

#include <optional>

#include <opencv2/core.hpp>

namespace graintwin::vision {

enum class SegmentationMethod {
  background,  // difference to a background frame (empty rig, or the frame before an event)
  otsu,        // global Otsu threshold after flattening the illumination
  adaptive,    // local mean threshold (for very uneven lighting, no background frame)
};

struct SegmentationOptions {
  SegmentationMethod method = SegmentationMethod::background;
  double pre_blur_sigma = 1.0;     // px, Gaussian smoothing before thresholding (noise)
  int morph_radius = 2;            // px, radius of the open/close structuring element
  bool suppress_shadows = true;    // background method: darker-but-same-colour pixels are shadow
  double shadow_min_ratio = 0.45;  // -, brightness ratio image/background above which ...
  double shadow_max_ratio = 0.92;  // -, ... and below which a same-colour pixel is a shadow
  double shadow_max_chroma = 0.06; // -, largest chromaticity change of a shadow pixel
  bool material_darker = true;     // otsu/adaptive: material darker than the backdrop
  int adaptive_block = 101;        // px, adaptive: odd neighbourhood size
  double adaptive_offset = 12;     // grey levels (0-255), adaptive: margin below the local mean
  int illumination_degree = 2;     // -, otsu: polynomial degree of the illumination fit (0 = none)
  double min_contrast = 12;        // grey levels (0-255): a weaker material/background step is
                                   // refused as "no material found"
};

struct Segmentation {
  cv::Mat mask;          // CV_8U, 255 = material (largest component only when asked)
  cv::Mat fraction;      // CV_32F, 0 = background level, 1 = material level; 0.5 = edge
  double contrast = 0;   // grey levels (0-255), median step between material and background
  double threshold = 0;  // -, threshold in `fraction` units that made the mask
  int shadow_pixels = 0; // pixels reclassified from material to shadow
};

// Segments `image` (8-bit BGR or grey) inside `roi` (whole image when empty). `background` is
// required for the background method. Throws InputError on a size mismatch or when no
// material/background contrast is found.
Segmentation segmentMaterial(const cv::Mat& image, const cv::Mat& background,
                             const SegmentationOptions& options, cv::Rect roi = {});

// Keeps the largest 8-connected component of `mask` (in place); returns its pixel count.
int keepLargestComponent(cv::Mat& mask);
// Removes the 8-connected components smaller than `fraction` of the largest (in place); returns
// the pixel count left.
int removeSmallComponents(cv::Mat& mask, double fraction);

}  // namespace graintwin::vision
