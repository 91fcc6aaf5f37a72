#include "graintwin/vision/segmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "graintwin/vision/illumination.h"
#include "input_location.h"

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

// Statistics of an 8-bit evidence image from one histogram: Otsu's split, and the median and
// robust spread of the background class and the median of the material class.
struct EvidenceStats {
  double otsu = 0, bg_median = 0, bg_sigma = 0, material_median = 0;
};

EvidenceStats evidenceStats(const cv::Mat& evidence) {
  // Histogram of every second row (the statistics do not need every pixel), four interleaved
  // sub-histograms so consecutive equal values do not stall on one counter.
  std::vector<double> h(256, 0);
  std::uint32_t sub[4][256] = {};
  for (int y = 0; y < evidence.rows; y += 2) {
    const uchar* p = evidence.ptr<uchar>(y);
    int x = 0;
    for (; x + 4 <= evidence.cols; x += 4)
      ++sub[0][p[x]], ++sub[1][p[x + 1]], ++sub[2][p[x + 2]], ++sub[3][p[x + 3]];
    for (; x < evidence.cols; ++x) ++sub[0][p[x]];
  }
  double total = 0, sum = 0;
  for (int i = 0; i < 256; ++i) {
    h[i] = double(sub[0][i]) + sub[1][i] + sub[2][i] + sub[3][i];
    total += h[i];
    sum += i * h[i];
  }
  // Otsu: the split maximising the between-class variance.
  double w0 = 0, s0 = 0, best = -1;
  int split = 0;
  for (int t = 0; t < 255; ++t) {
    w0 += h[t];
    s0 += t * h[t];
    const double w1 = total - w0;
    if (w0 <= 0 || w1 <= 0) continue;
    const double m0 = s0 / w0, m1 = (sum - s0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) best = between, split = t;
  }
  auto median = [&](int lo, int hi) {  // over bins [lo, hi]
    double n = 0;
    for (int i = lo; i <= hi; ++i) n += h[i];
    double acc = 0;
    for (int i = lo; i <= hi; ++i)
      if ((acc += h[i]) >= 0.5 * n) return double(i);
    return double(hi);
  };
  EvidenceStats st;
  st.otsu = split;
  st.bg_median = median(0, split);
  st.material_median = median(split + 1, 255);
  // Median absolute deviation of the background class, from the same histogram.
  std::vector<double> dev(256, 0);
  double n = 0;
  for (int i = 0; i <= split; ++i)
    dev[static_cast<int>(std::abs(i - st.bg_median))] += h[i], n += h[i];
  double acc = 0;
  for (int d = 0; d < 256; ++d)
    if ((acc += dev[d]) >= 0.5 * n) {
      st.bg_sigma = 1.4826 * d;
      break;
    }
  return st;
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

double noiseFloor(const EvidenceStats& st) {
  return st.bg_median + 5.0 * std::max(0.5, st.bg_sigma);
}

void requireContrast(const EvidenceStats& st, const SegmentationOptions& o) {
  const double c = st.material_median - st.bg_median;
  if (c < o.min_contrast)
    noMaterial("the largest step between material and background is " +
               std::to_string(static_cast<int>(c)) + " grey levels, below the " +
               std::to_string(static_cast<int>(o.min_contrast)) + " required");
}

// Mask and fraction from an evidence image with one contrast for the whole image.
Segmentation fromEvidence(const cv::Mat& evidence, const SegmentationOptions& o) {
  const EvidenceStats st = evidenceStats(evidence);
  requireContrast(st, o);
  Segmentation s;
  s.evidence = evidence;
  s.offset = st.bg_median;
  s.contrast = st.material_median - st.bg_median;
  const double t = std::max(noiseFloor(st), std::min(st.otsu, st.bg_median + 0.5 * s.contrast));
  cv::threshold(evidence, s.mask, t, 255, cv::THRESH_BINARY);
  s.threshold = (t - st.bg_median) / s.contrast;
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
      double chroma = 0, to_material = 0, to_background = 0;
      for (int c = 0; c < 3; ++c) {
        chroma += std::abs(a[x][c] / sa - b[x][c] / sb);
        to_material += std::abs(a[x][c] - material[c]);
        to_background += std::abs(double(a[x][c]) - b[x][c]);
      }
      if (chroma > o.shadow_max_chroma || to_material < 0.5 * to_background) continue;
      m[x] = 0;
      ++removed;
    }
  }
  return removed;
}

// Mean colour over the mask from every fourth row, rounded to whole grey levels (an integer
// scalar keeps OpenCV's arithmetic on its 8-bit path).
cv::Scalar meanColour(const cv::Mat& image, const cv::Mat& mask) {
  const int cn = image.channels();
  double sum[3] = {0, 0, 0}, n = 0;
  for (int y = 0; y < image.rows; y += 4) {
    const uchar* p = image.ptr<uchar>(y);
    const uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < image.cols; ++x)
      if (m[x]) {
        for (int c = 0; c < cn; ++c) sum[c] += p[x * cn + c];
        ++n;
      }
  }
  if (n == 0) return cv::mean(image, mask);
  cv::Scalar s;
  for (int c = 0; c < cn; ++c) s[c] = std::round(sum[c] / n);
  return s;
}

cv::Mat smoothedEvidence(const cv::Mat& diff_colour, double sigma) {
  cv::Mat e = greyOf(diff_colour);
  if (sigma > 0) {
    const int k = std::max(3, 2 * static_cast<int>(std::ceil(2.5 * sigma)) + 1);
    cv::GaussianBlur(e, e, cv::Size(k, k), sigma, sigma, cv::BORDER_REPLICATE);
  }
  return e;
}

// The difference to the background is normalised by the difference the material would make at
// that pixel (|background - material colour|), so the material is found as well against a dark
// base as against a bright backdrop; 0.5 of it is the edge.
Segmentation byBackground(const cv::Mat& image, const cv::Mat& background,
                          const SegmentationOptions& o) {
  cv::Mat diff;
  cv::absdiff(image, background, diff);
  Segmentation s;
  s.evidence = smoothedEvidence(diff, o.pre_blur_sigma);
  const EvidenceStats st = evidenceStats(s.evidence);
  requireContrast(st, o);
  cv::Mat first;
  cv::threshold(s.evidence, first, st.otsu, 255, cv::THRESH_BINARY);
  const cv::Scalar material_colour = meanColour(image, first);
  cv::Mat expected_diff;
  cv::absdiff(background, material_colour, expected_diff);  // integer scalar: the 8-bit path
  s.expected = greyOf(expected_diff);
  s.offset = st.bg_median;
  s.min_scale = o.min_contrast;
  s.contrast = st.material_median - st.bg_median;
  s.threshold = 0.5;
  // fraction > 0.5  <=>  evidence > offset + 0.5 max(expected, min_scale)
  cv::Mat floor_scale, half, above_half, above_noise;
  cv::max(s.expected, o.min_contrast, floor_scale);
  floor_scale.convertTo(half, CV_8U, 0.5, s.offset);
  cv::compare(s.evidence, half, above_half, cv::CMP_GT);
  cv::threshold(s.evidence, above_noise, noiseFloor(st), 255, cv::THRESH_BINARY);
  cv::bitwise_and(above_half, above_noise, s.mask);
  if (o.suppress_shadows)
    s.shadow_pixels = removeShadows(image, background, s.mask, material_colour, o);
  return s;
}

// Otsu's split of an 8-bit image into two or, where the image clearly has three grey levels
// (material, a base seen from above, the backdrop), three classes. Classes: [0, low],
// (low, high], (high, 255]; two classes when low == high.
struct LevelSplit {
  int low = 0, high = 0;
  bool three = false;
};

LevelSplit otsuLevels(const cv::Mat& grey8) {
  std::vector<double> h(256, 0);
  for (int y = 0; y < grey8.rows; y += 2) {
    const uchar* p = grey8.ptr<uchar>(y);
    for (int x = 0; x < grey8.cols; ++x) h[p[x]] += 1;
  }
  std::vector<double> w(257, 0), m(257, 0);  // prefix sums of counts and of i * counts
  for (int i = 0; i < 256; ++i) w[i + 1] = w[i] + h[i], m[i + 1] = m[i] + i * h[i];
  const double n = w[256], mean = m[256] / n;
  double var = 0;
  for (int i = 0; i < 256; ++i) var += h[i] * (i - mean) * (i - mean);
  auto classTerm = [&](int a, int b) {  // omega (mu - mean)^2 over bins [a, b]
    const double wc = w[b + 1] - w[a];
    if (wc <= 0) return -1e300;
    const double mu = (m[b + 1] - m[a]) / wc;
    return wc * (mu - mean) * (mu - mean);
  };
  auto classMean = [&](int a, int b) { return (m[b + 1] - m[a]) / std::max(1.0, w[b + 1] - w[a]); };
  LevelSplit two, three;
  double best2 = -1, best3 = -1;
  for (int t = 0; t < 255; ++t) {
    const double b = classTerm(0, t) + classTerm(t + 1, 255);
    if (b > best2) best2 = b, two.low = two.high = t;
  }
  for (int t1 = 0; t1 < 254; ++t1)
    for (int t2 = t1 + 1; t2 < 255; ++t2) {
      const double b = classTerm(0, t1) + classTerm(t1 + 1, t2) + classTerm(t2 + 1, 255);
      if (b > best3) best3 = b, three.low = t1, three.high = t2;
    }
  three.three = true;
  if (var <= 0) return two;
  const double m0 = classMean(0, three.low), m1 = classMean(three.low + 1, three.high),
               m2 = classMean(three.high + 1, 255);
  const double w1 = (w[three.high + 1] - w[three.low + 1]) / n;
  const double span = std::max(1.0, m2 - m0);
  // A third level counts when it explains much more variance, holds a real share of the image
  // and lies well apart from both others (not a shading split of the material or backdrop).
  const bool distinct = (best3 - best2) / var > 0.03 && w1 > 0.01 && (m1 - m0) > 0.25 * span &&
                        (m2 - m1) > 0.15 * span;
  return distinct ? three : two;
}

// Rows sampled by the statistics of large images: every second row, every fourth and more
// from 540 rows on (about 270 rows: the statistics do not need every pixel).
int sampledRowStep(const cv::Mat& m) {
  return std::max(2, m.rows / 270);
}

// Median of `img` where `mask` is set (with `outside`, where it is not), from sampled rows.
double median8u(const cv::Mat& img, const cv::Mat& mask, bool outside = false) {
  std::uint32_t h[256] = {};
  for (int y = 0; y < img.rows; y += sampledRowStep(img)) {
    const uchar* p = img.ptr<uchar>(y);
    const uchar* q = mask.ptr<uchar>(y);
    for (int x = 0; x < img.cols; ++x) h[p[x]] += (q[x] != 0) != outside;
  }
  double n = 0;
  for (const std::uint32_t c : h) n += c;
  double acc = 0;
  for (int i = 0; i < 256; ++i)
    if ((acc += h[i]) >= 0.5 * n) return i;
  return 0;
}

// Mean of a CV_32F image where `mask` is set, from sampled rows.
double meanOver(const cv::Mat& f32, const cv::Mat& mask) {
  double sum = 0, n = 0;
  for (int y = 0; y < f32.rows; y += sampledRowStep(f32)) {
    const float* p = f32.ptr<float>(y);
    const uchar* q = mask.ptr<uchar>(y);
    for (int x = 0; x < f32.cols; ++x)
      if (q[x]) sum += p[x], n += 1;
  }
  return n > 0 ? sum / n : 0;
}

// Without a background frame: Otsu after dividing out the illumination (fitted to the backdrop
// class), then a background image is synthesised around the material (the nearest non-material
// grey level within 4 px, by dilation) so that edges against the backdrop and against a base seen
// from above are both placed at their own 50 % level, as with background subtraction.
// The illumination field of `grey` (CV_32F), fitted to the backdrop class in three passes (each
// pass's flattened image gives the next one's backdrop). An image of 540 rows and columns or
// more is fitted on a copy reduced 2x or more (about 270 px on its smaller side: the field is a
// degree-2 polynomial) and the field enlarged again; smaller images are fitted as they are.
cv::Mat illuminationField(const cv::Mat& grey, const SegmentationOptions& o) {
  const int factor = std::max(1, std::min(grey.cols, grey.rows) / 270);
  cv::Mat small = grey;
  if (factor > 1)
    cv::resize(grey, small, cv::Size(grey.cols / factor, grey.rows / factor), 0, 0, cv::INTER_AREA);
  cv::Mat flat = small, flat8, backdrop, field;
  for (int pass = 0; pass < 3; ++pass) {
    cv::normalize(flat, flat8, 0, 255, cv::NORM_MINMAX, CV_8U);
    if (!o.material_darker) flat8 = 255 - flat8;  // material is the dark class
    cv::threshold(flat8, backdrop, otsuLevels(flat8).high, 255, cv::THRESH_BINARY);
    field = fitIllumination(small, backdrop, o.illumination_degree);
    cv::divide(small, cv::max(field, 1.0), flat, cv::mean(field)[0]);
  }
  if (factor == 1) return field;
  cv::Mat full;
  cv::resize(field, full, grey.size(), 0, 0, cv::INTER_LINEAR);
  return full;
}

Segmentation byOtsu(const cv::Mat& image, const SegmentationOptions& o) {
  cv::Mat grey;
  smoothed(greyOf(image), o.pre_blur_sigma).convertTo(grey, CV_32F);
  cv::Mat flat = grey, flat8, backdrop;
  if (o.illumination_degree > 0) {
    const cv::Mat field = illuminationField(grey, o);
    cv::divide(grey, cv::max(field, 1.0), flat, cv::mean(field)[0]);
  }
  cv::normalize(flat, flat8, 0, 255, cv::NORM_MINMAX, CV_8U);
  if (!o.material_darker) flat8 = 255 - flat8;  // material is the dark class from here on
  const LevelSplit split = otsuLevels(flat8);
  Segmentation s;
  cv::Mat material;
  cv::threshold(flat8, material, split.low, 255, cv::THRESH_BINARY_INV);
  cv::threshold(flat8, backdrop, split.high, 255, cv::THRESH_BINARY);
  // Contrast in the image's own grey levels (before normalisation).
  const double contrast_grey = std::abs(meanOver(flat, backdrop) - meanOver(flat, material));
  if (cv::countNonZero(material) == 0 || contrast_grey < o.min_contrast)
    noMaterial("the largest step between material and background is " +
               std::to_string(static_cast<int>(contrast_grey)) + " grey levels, below the " +
               std::to_string(static_cast<int>(o.min_contrast)) + " required");
  const double material_level = median8u(flat8, material);
  cv::Mat levels = flat8.clone(), local_background;
  levels.setTo(0, material);
  cv::dilate(levels, local_background, cv::getStructuringElement(cv::MORPH_RECT, {9, 9}));
  cv::subtract(local_background, flat8, s.evidence);  // saturates at 0
  cv::subtract(local_background, cv::Scalar(material_level), s.expected);
  s.offset = median8u(s.evidence, material, true);
  s.min_scale = o.min_contrast;
  s.contrast = median8u(flat8, backdrop) - material_level;
  s.threshold = 0.5;
  s.mask = material;
  return s;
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

namespace {

double keepRegions(Segmentation& s, double fraction_of_largest) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(s.mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<double> areas;
  double largest = 0;
  for (const auto& c : contours) {
    areas.push_back(cv::contourArea(c) + 0.5 * c.size());  // pixel area incl. the boundary
    largest = std::max(largest, areas.back());
  }
  s.regions.clear();
  double kept = 0;
  for (size_t i = 0; i < contours.size(); ++i)
    if (areas[i] >= fraction_of_largest * largest && largest > 0) {
      s.regions.push_back(std::move(contours[i]));
      kept += areas[i];
    }
  s.mask.setTo(0);
  if (!s.regions.empty()) cv::drawContours(s.mask, s.regions, -1, 255, cv::FILLED);
  return kept;
}

}  // namespace

double keepLargestComponent(Segmentation& s) {
  return keepRegions(s, 1.0);
}

double removeSmallComponents(Segmentation& s, double fraction) {
  return keepRegions(s, fraction);
}

Segmentation segmentMaterial(const cv::Mat& image, const cv::Mat& background,
                             const SegmentationOptions& options, cv::Rect roi) {
  if (image.empty()) GT_INPUT_ERROR(InputLocation{}, "empty image");
  const cv::Rect full(0, 0, image.cols, image.rows);
  if (roi.area() == 0) roi = full;
  if ((roi & full) != roi)
    GT_INPUT_ERROR(atKey("camera.roi_px"), "region of interest lies outside the " +
                                               std::to_string(image.cols) + "x" +
                                               std::to_string(image.rows) + " image");
  Segmentation part;
  switch (options.method) {
    case SegmentationMethod::background:
      if (background.empty())
        GT_INPUT_ERROR(atKey("--background"), "background subtraction needs a background frame");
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
  part.roi = roi;
  if (roi == full) return part;
  Segmentation s = part;
  auto place = [&](const cv::Mat& m) {
    if (m.empty()) return m;
    cv::Mat out = cv::Mat::zeros(image.size(), m.type());
    m.copyTo(out(roi));
    return out;
  };
  s.mask = place(part.mask);
  s.evidence = place(part.evidence);
  s.expected = place(part.expected);
  return s;
}

}  // namespace graintwin::vision
