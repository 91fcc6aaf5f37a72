#include "graintwin/vision/segmentation.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "input_location.h"
#include "graintwin/vision/illumination.h"

namespace graintwin::vision {
namespace {

cv::Mat greyOf(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat g;
  cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
  return g;
}

cv::Mat smoothed(const cv::Mat& image, double sigma) {
  if (sigma <= 0) return image;
  cv::Mat out;
  cv::GaussianBlur(image, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  return out;
}

// Median of an 8-bit image over `mask` (or all pixels when mask is empty), from its histogram.
double median8u(const cv::Mat& img, const cv::Mat& mask) {
  const int channels[] = {0};
  const int bins[] = {256};
  float range[] = {0, 256};
  const float* ranges[] = {range};
  cv::Mat hist;
  cv::calcHist(&img, 1, channels, mask, hist, 1, bins, ranges);
  const double total = cv::sum(hist)[0];
  if (total <= 0) return 0;
  double acc = 0;
  for (int i = 0; i < 256; ++i) {
    acc += hist.at<float>(i);
    if (acc >= 0.5 * total) return i;
  }
  return 255;
}

// Median absolute deviation, scaled to a Gaussian sigma.
double robustSigma8u(const cv::Mat& img, const cv::Mat& mask, double median) {
  cv::Mat dev;
  cv::absdiff(img, cv::Scalar(median), dev);
  return 1.4826 * median8u(dev, mask);
}

void openClose(cv::Mat& mask, int radius) {
  if (radius <= 0) return;
  const cv::Mat k =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, k);
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, k);
}

[[noreturn]] void noMaterial(const std::string& why) {
  GT_INPUT_ERROR(InputLocation{}, "no material found: " + why);
}

// Turns a material-evidence image (8-bit, 0 = like the background) into mask and fraction.
Segmentation fromEvidence(const cv::Mat& evidence, const SegmentationOptions& o) {
  Segmentation s;
  cv::Mat otsu_mask;
  const double t_otsu = cv::threshold(evidence, otsu_mask, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  const cv::Mat not_material = ~otsu_mask;
  const double bg_median = median8u(evidence, not_material);
  const double bg_sigma = std::max(0.5, robustSigma8u(evidence, not_material, bg_median));
  const double material = median8u(evidence, otsu_mask);
  s.contrast = material - bg_median;
  if (s.contrast < o.min_contrast)
    noMaterial("the largest step between material and background is " +
               std::to_string(static_cast<int>(s.contrast)) + " grey levels, below the " +
               std::to_string(static_cast<int>(o.min_contrast)) + " required");
  const double noise_floor = bg_median + 5.0 * bg_sigma;
  const double t = std::max(noise_floor, std::min(t_otsu, bg_median + 0.5 * s.contrast));
  cv::threshold(evidence, s.mask, t, 255, cv::THRESH_BINARY);
  evidence.convertTo(s.fraction, CV_32F, 1.0 / s.contrast, -bg_median / s.contrast);
  s.threshold = (t - bg_median) / s.contrast;
  return s;
}

// Material pixels that are only a darker copy of the background (same chromaticity) and look
// less like the material than like the background are shadow. The last condition keeps dark grey
// material in front of a grey base: it is as dark a copy of the base as a shadow would be.
int removeShadows(const cv::Mat& image, const cv::Mat& background, cv::Mat& mask,
                  const cv::Scalar& material, const SegmentationOptions& o) {
  if (image.channels() != 3) return 0;
  int removed = 0;
  for (int y = 0; y < mask.rows; ++y) {
    uchar* m = mask.ptr<uchar>(y);
    const cv::Vec3b* a = image.ptr<cv::Vec3b>(y);
    const cv::Vec3b* b = background.ptr<cv::Vec3b>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (!m[x]) continue;
      const double sa = a[x][0] + a[x][1] + a[x][2], sb = b[x][0] + b[x][1] + b[x][2];
      if (sb < 60 || sa < 15) continue;
      const double ratio = sa / sb;
      if (ratio < o.shadow_min_ratio || ratio > o.shadow_max_ratio) continue;
      double chroma = 0;
      for (int c = 0; c < 3; ++c) chroma += std::abs(a[x][c] / sa - b[x][c] / sb);
      if (chroma > o.shadow_max_chroma) continue;
      double to_material = 0, to_background = 0;
      for (int c = 0; c < 3; ++c) {
        to_material += std::abs(a[x][c] - material[c]);
        to_background += std::abs(double(a[x][c]) - b[x][c]);
      }
      if (to_material < 0.5 * to_background) continue;
      m[x] = 0;
      ++removed;
    }
  }
  return removed;
}

// The difference to the background is normalised by the difference the material would make at
// that pixel (|background - material colour|), so the material is found as well against a dark
// base as against a bright backdrop; 0.5 of it is the edge.
Segmentation byBackground(const cv::Mat& image, const cv::Mat& background,
                          const SegmentationOptions& o) {
  const cv::Mat a = smoothed(image, o.pre_blur_sigma), b = smoothed(background, o.pre_blur_sigma);
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Mat evidence = greyOf(diff);
  Segmentation first = fromEvidence(evidence, o);  // Otsu split, noise floor, contrast check
  const cv::Scalar material_colour = cv::mean(a, first.mask);
  cv::Mat expected_diff;
  cv::absdiff(b, material_colour, expected_diff);
  cv::Mat expected = greyOf(expected_diff);
  Segmentation s;
  s.contrast = median8u(expected, first.mask);
  cv::Mat expected_f, evidence_f;
  cv::max(expected, o.min_contrast, expected);
  expected.convertTo(expected_f, CV_32F);
  evidence.convertTo(evidence_f, CV_32F);
  cv::divide(evidence_f, expected_f, s.fraction);
  const cv::Mat not_material = ~first.mask;
  const double bg_median = median8u(evidence, not_material);
  const double noise_floor = bg_median + 5.0 * std::max(0.5, robustSigma8u(evidence, not_material, bg_median));
  s.threshold = 0.5;
  cv::Mat above_half, above_noise;
  cv::compare(s.fraction, s.threshold, above_half, cv::CMP_GT);
  cv::compare(evidence, noise_floor, above_noise, cv::CMP_GT);
  cv::bitwise_and(above_half, above_noise, s.mask);
  if (o.suppress_shadows) s.shadow_pixels = removeShadows(a, b, s.mask, material_colour, o);
  return s;
}

Segmentation byOtsu(const cv::Mat& image, const SegmentationOptions& o) {
  cv::Mat grey;
  greyOf(smoothed(image, o.pre_blur_sigma)).convertTo(grey, CV_32F);
  cv::Mat flat = grey;
  cv::Mat grey8, backdrop;
  for (int pass = 0; pass < (o.illumination_degree > 0 ? 3 : 1); ++pass) {
    cv::normalize(flat, grey8, 0, 255, cv::NORM_MINMAX, CV_8U);
    cv::threshold(grey8, backdrop, 0, 255,
                  (o.material_darker ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV) | cv::THRESH_OTSU);
    if (o.illumination_degree <= 0) break;
    const cv::Mat field = fitIllumination(grey, backdrop, o.illumination_degree);
    const double level = cv::mean(field)[0];
    cv::divide(grey, cv::max(field, 1.0), flat, level);
  }
  // Evidence of material: how far below (or above) the backdrop level a pixel is.
  cv::Mat evidence;
  const double backdrop_level = cv::mean(flat, backdrop)[0];
  cv::Mat signed_diff = o.material_darker ? backdrop_level - flat : flat - backdrop_level;
  signed_diff.convertTo(evidence, CV_8U);  // saturates negatives at 0
  return fromEvidence(evidence, o);
}

Segmentation byAdaptive(const cv::Mat& image, const SegmentationOptions& o) {
  const cv::Mat grey = greyOf(smoothed(image, o.pre_blur_sigma));
  const int block = o.adaptive_block | 1;
  cv::Mat local;
  cv::blur(grey, local, cv::Size(block, block), {-1, -1}, cv::BORDER_REPLICATE);
  cv::Mat evidence;
  if (o.material_darker)
    cv::subtract(local, grey, evidence);
  else
    cv::subtract(grey, local, evidence);
  Segmentation s = fromEvidence(evidence, o);
  cv::threshold(evidence, s.mask, o.adaptive_offset, 255, cv::THRESH_BINARY);
  s.threshold = o.adaptive_offset / s.contrast;
  return s;
}

}  // namespace

int keepLargestComponent(cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area)
      best = i, best_area = stats.at<int>(i, cv::CC_STAT_AREA);
  if (best == 0) {
    mask.setTo(0);
    return 0;
  }
  cv::compare(labels, best, mask, cv::CMP_EQ);
  return best_area;
}

int removeSmallComponents(cv::Mat& mask, double fraction) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int largest = 0;
  for (int i = 1; i < n; ++i) largest = std::max(largest, stats.at<int>(i, cv::CC_STAT_AREA));
  std::vector<uchar> keep(n, 0);
  int left = 0;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= fraction * largest)
      keep[i] = 255, left += stats.at<int>(i, cv::CC_STAT_AREA);
  for (int y = 0; y < mask.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < mask.cols; ++x) m[x] = keep[l[x]];
  }
  return left;
}

Segmentation segmentMaterial(const cv::Mat& image, const cv::Mat& background,
                             const SegmentationOptions& options, cv::Rect roi) {
  if (image.empty()) GT_INPUT_ERROR(InputLocation{}, "empty image");
  const cv::Rect full(0, 0, image.cols, image.rows);
  if (roi.area() == 0) roi = full;
  if ((roi & full) != roi)
    GT_INPUT_ERROR(atKey("camera.roi"),
                   "region of interest lies outside the " + std::to_string(image.cols) + "x" +
                       std::to_string(image.rows) + " image");
  Segmentation part;
  switch (options.method) {
    case SegmentationMethod::background:
      if (background.empty())
        GT_INPUT_ERROR(atKey("--background"),
                       "background subtraction needs a background frame");
      if (background.size() != image.size() || background.type() != image.type())
        GT_INPUT_ERROR(atKey("--background"),
                       "background frame is " + std::to_string(background.cols) + "x" +
                           std::to_string(background.rows) + " px, the image " +
                           std::to_string(image.cols) + "x" + std::to_string(image.rows));
      part = byBackground(image(roi), background(roi), options);
      break;
    case SegmentationMethod::otsu:
      part = byOtsu(image(roi), options);
      break;
    case SegmentationMethod::adaptive:
      part = byAdaptive(image(roi), options);
      break;
  }
  openClose(part.mask, options.morph_radius);
  if (roi == full) return part;
  Segmentation s = part;
  s.mask = cv::Mat::zeros(image.size(), CV_8U);
  s.fraction = cv::Mat::zeros(image.size(), CV_32F);
  part.mask.copyTo(s.mask(roi));
  part.fraction.copyTo(s.fraction(roi));
  return s;
}

}  // namespace graintwin::vision
