// Material against background: a binary mask and a soft "material fraction" image whose 0.5
// level is the edge (used for sub-pixel profiles).
#pragma once

#include <algorithm>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace graintwin::vision {

enum class SegmentationMethod {
  background,  // difference to a background frame (empty rig, or the frame before an event)
  otsu,        // global Otsu threshold after flattening the illumination
  adaptive,    // local mean threshold (for very uneven lighting, no background frame)
};

struct SegmentationOptions {
  SegmentationMethod method = SegmentationMethod::background;  // see SegmentationMethod
  double pre_blur_sigma = 1.0;      // px, Gaussian smoothing before thresholding (noise)
  int morph_radius = 2;             // px, radius of the open/close structuring element
  bool suppress_shadows = true;     // background method: darker-but-same-colour pixels are shadow
  double shadow_min_ratio = 0.45;   // -, brightness ratio image/background above which ...
  double shadow_max_ratio = 0.92;   // -, ... and below which a same-colour pixel is a shadow
  double shadow_max_chroma = 0.06;  // -, largest chromaticity change of a shadow pixel
  bool material_darker = true;      // otsu/adaptive: material darker than the backdrop
  int adaptive_block = 101;         // px, adaptive: odd neighbourhood size
  double adaptive_offset = 12;      // grey levels (0-255), adaptive: margin below the local mean
  int illumination_degree = 2;      // -, otsu: polynomial degree of the illumination fit (0 = none)
  double min_contrast = 12;         // grey levels (0-255): a weaker material/background step is
                                    // refused as "no material found"
};

// The result of a segmentation. The material fraction is evaluated on demand (only edge pixels
// need it): fraction = (evidence - offset) / scale, with scale the per-pixel `expected` image
// (the difference the material makes against this pixel's background) or the constant `contrast`.
struct Segmentation {
  cv::Mat mask;           // CV_8U, 255 = material (the kept regions, holes filled, once selected)
  cv::Mat evidence;       // CV_8U, grey levels of material evidence (0 = like the background)
  cv::Mat expected;       // CV_8U, evidence the material gives at each pixel (empty: constant)
  double offset = 0;      // grey levels, evidence of the background
  double contrast = 0;    // grey levels (0-255), median step between material and background
  double min_scale = 1;   // grey levels, floor of the per-pixel scale
  double threshold = 0;   // -, threshold in fraction units that made the mask
  int shadow_pixels = 0;  // pixels reclassified from material to shadow
  cv::Rect roi;           // px, region that was segmented
  std::vector<std::vector<cv::Point>> regions;  // px, outer contours of the kept regions

  // Material fraction at a pixel: 0 background, 1 material, 0.5 the edge.
  double fractionAt(int y, int x) const {
    const double scale =
        expected.empty() ? contrast : std::max<double>(expected.at<uchar>(y, x), min_scale);
    return (evidence.at<uchar>(y, x) - offset) / scale;
  }
};

// Segments `image` (8-bit BGR or grey) inside `roi` (whole image when empty). `background` is
// required for the background method. Throws InputError on a size mismatch or when no
// material/background contrast is found. All images of the result have the full image size.
Segmentation segmentMaterial(const cv::Mat& image, const cv::Mat& background,
                             const SegmentationOptions& options, cv::Rect roi = {});

// Keeps the largest 8-connected region of `s.mask` (outer contour, holes filled); fills
// s.regions; returns its area in pixels (0 when the mask is empty).
double keepLargestComponent(Segmentation& s);
// Keeps the regions of at least `fraction` of the largest one's area; returns their total area.
double removeSmallComponents(Segmentation& s, double fraction);

}  // namespace graintwin::vision
