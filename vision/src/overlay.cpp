#include "graintwin/vision/overlay.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "graintwin/core/units.h"

namespace graintwin::vision {
namespace {

const cv::Scalar kMask{0, 200, 255};    // orange: mask outline
const cv::Scalar kProfile{255, 80, 0};  // blue: measured profile
const cv::Scalar kFit{0, 0, 255};       // red: fitted lines
const cv::Scalar kBase{0, 160, 0};      // green: base line and axis

cv::Mat colourCopy(const cv::Mat& image) {
  cv::Mat out;
  if (image.channels() == 1)
    cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  else
    out = image.clone();
  return out;
}

void outline(cv::Mat& out, const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(out, contours, -1, kMask, 1, cv::LINE_AA);
}

cv::Point px(cv::Point2d p) {
  return {cvRound(p.x), cvRound(p.y)};
}

double textScale(const cv::Mat& out) {
  return std::max(0.35, std::min(out.cols / 1600.0, out.rows / 600.0));
}

// The words of `text` in lines no wider than `width` px at `scale` (a word wider than that is
// cut between characters).
std::vector<std::string> wrapped(const std::string& text, double scale, int width) {
  auto fits = [&](const std::string& t) {
    int base = 0;
    return cv::getTextSize(t, cv::FONT_HERSHEY_SIMPLEX, scale, 3, &base).width <= width;
  };
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream words(text);
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (fits(longer)) {
      line = longer;
      continue;
    }
    if (!line.empty()) lines.push_back(line);
    line.clear();
    while (!fits(word) && word.size() > 1) {
      size_t n = word.size() - 1;
      while (n > 1 && !fits(word.substr(0, n))) --n;
      lines.push_back(word.substr(0, n));
      word = word.substr(n);
    }
    line = word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// Writes `text` from text line `line` on, wrapped inside the image; returns the next free line.
int label(cv::Mat& out, const std::string& text, int line) {
  const double scale = textScale(out);
  const int margin = 8, step = std::max(1, static_cast<int>(22 * scale / 0.6));
  for (const std::string& l : wrapped(text, scale, out.cols - 2 * margin)) {
    const cv::Point at(margin, (line + 1) * step);
    if (at.y > out.rows - 2) break;  // no room left in the image
    cv::putText(out, l, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 3, cv::LINE_AA);
    cv::putText(out, l, at, cv::FONT_HERSHEY_SIMPLEX, scale, {255, 255, 255}, 1, cv::LINE_AA);
    ++line;
  }
  return line;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Pixel of a point given in the base frame (x along the base from `a`, h above it).
struct BaseFrame {
  cv::Point2d origin, along, up;  // plane metres
  const PlaneMapping* mapping;
  cv::Point2d pixel(double x, double h) const {
    return mapping->toPixel(origin + along * x + up * h);
  }
};

BaseFrame frameOf(cv::Point2d a_px, cv::Point2d b_px, const PlaneMapping& m) {
  const cv::Point2d a = m.toPlane(a_px), b = m.toPlane(b_px);
  cv::Point2d e = b - a;
  e /= std::hypot(e.x, e.y);
  if (e.x < 0) e = -e;
  return {a, e, {-e.y, e.x}, &m};
}

void drawFlank(cv::Mat& out, const BaseFrame& f, const FlankFit& fit, double axis_x) {
  if (!fit.valid) return;
  // The fit is in the base frame (x before centring): h = intercept + slope x.
  const cv::Point2d p0 = f.pixel(fit.x_min, fit.intercept + fit.slope * fit.x_min);
  const cv::Point2d p1 = f.pixel(fit.x_max, fit.intercept + fit.slope * fit.x_max);
  cv::line(out, px(p0), px(p1), kFit, 2, cv::LINE_AA);
  (void)axis_x;
}

}  // namespace

cv::Mat drawPileOverlay(const cv::Mat& image, const PileImageResult& r, const PlaneMapping& m) {
  cv::Mat out = colourCopy(image);
  outline(out, r.segmentation.mask);
  const BaseFrame f = frameOf(r.base_left_px, r.base_right_px, m);
  const double axis = r.observables.axis_x;
  std::vector<cv::Point> poly;
  for (size_t i = 0; i < r.profile.size(); ++i)
    poly.push_back(px(f.pixel(r.profile.x[i] + axis, r.profile.h[i])));
  cv::polylines(out, poly, false, kProfile, 1, cv::LINE_AA);
  const double half = 0.6 * r.observables.base_diameter;
  cv::line(out, px(f.pixel(axis - half, 0)), px(f.pixel(axis + half, 0)), kBase, 1, cv::LINE_AA);
  cv::line(out, px(f.pixel(axis, 0)), px(f.pixel(axis, r.observables.pile_height)), kBase, 1,
           cv::LINE_AA);
  drawFlank(out, f, r.observables.left, axis);
  drawFlank(out, f, r.observables.right, axis);
  // The base line between the toes (or across the region when given), thicker.
  cv::line(out, px(r.base.left_px), px(r.base.right_px), kBase, 2, cv::LINE_AA);
  const auto& o = r.observables;
  int line = label(
      out,
      fmt("left %.2f deg", o.left.angle / units::deg) + (o.left.valid ? "" : " (no fit)") +
          fmt(", right %.2f deg", o.right.angle / units::deg) + (o.right.valid ? "" : " (no fit)"),
      0);
  line = label(out,
               fmt("height %.1f mm", o.pile_height / units::mm) +
                   fmt(", base %.1f mm", o.base_diameter / units::mm) +
                   fmt(", stderr %.2f deg", o.angle_fit_stderr / units::deg),
               line);
  line = label(out,
               fmt("base row %.1f px", r.base.rowAt(r.axis_base_px.x)) + " (" +
                   baseMethodName(r.base.method) + fmt(", confidence %.2f)", r.base.confidence),
               line);
  if (!o.warnings.empty())
    label(out, std::to_string(o.warnings.size()) + " warning(s): " + o.warnings[0], line);
  return out;
}

cv::Mat drawDrumOverlay(const cv::Mat& image, const DrumResult& r, double px_per_m) {
  cv::Mat out = colourCopy(image);
  cv::circle(out, px(r.circle.centre), cvRound(r.circle.radius), kBase, 1, cv::LINE_AA);
  std::vector<cv::Point> poly;
  for (const cv::Point2d& p : r.surface_px) poly.push_back(px(p));
  cv::polylines(out, poly, false, kProfile, 1, cv::LINE_AA);
  auto toPx = [&](double x, double h) {
    return px({r.circle.centre.x + x * px_per_m, r.circle.centre.y - h * px_per_m});
  };
  const double h0 = r.fit.intercept + r.fit.slope * r.fit_x_min;
  const double h1 = r.fit.intercept + r.fit.slope * r.fit_x_max;
  cv::line(out, toPx(r.fit_x_min, h0), toPx(r.fit_x_max, h1), kFit, 2, cv::LINE_AA);
  label(out,
        fmt("dynamic angle %.2f deg", r.dynamic_angle / units::deg) +
            fmt(" +- %.2f", r.dynamic_angle_stderr / units::deg),
        0);
  return out;
}

cv::Mat drawHopperOverlay(const cv::Mat& image, const HopperImageResult& r, const PlaneMapping& m) {
  cv::Mat out = colourCopy(image);
  outline(out, r.segmentation.mask);
  const BaseFrame f = frameOf(r.base_left_px, r.base_right_px, m);
  std::vector<cv::Point> poly;
  for (size_t i = 0; i < r.surface.size(); ++i)
    poly.push_back(px(f.pixel(r.surface.x[i], r.surface.h[i])));
  cv::polylines(out, poly, false, kProfile, 1, cv::LINE_AA);
  // Crater flanks: fitted on h' = top - h, so h = top - (intercept + slope x).
  const double top =
      r.drained.crater_depth +
      (r.surface.empty() ? 0 : *std::min_element(r.surface.h.begin(), r.surface.h.end()));
  for (const FlankFit* fit : {&r.drained.left, &r.drained.right}) {
    if (!fit->valid) continue;
    const cv::Point2d p0 = f.pixel(fit->x_min, top - (fit->intercept + fit->slope * fit->x_min));
    const cv::Point2d p1 = f.pixel(fit->x_max, top - (fit->intercept + fit->slope * fit->x_max));
    cv::line(out, px(p0), px(p1), kFit, 2, cv::LINE_AA);
  }
  label(out,
        fmt("drained angle %.2f deg", r.drained.angle / units::deg) +
            fmt(" +- %.2f", r.drained.angle_stderr / units::deg),
        0);
  return out;
}

}  // namespace graintwin::vision
