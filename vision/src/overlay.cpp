#include "graintwin/vision/overlay.h"

#include <cmath>
#include <cstdio>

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

void label(cv::Mat& out, const std::string& text, int line) {
  const double scale = std::max(0.4, out.cols / 1600.0);
  const cv::Point at(8, static_cast<int>((line + 1) * 22 * scale / 0.6));
  cv::putText(out, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(out, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {255, 255, 255}, 1, cv::LINE_AA);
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
  const auto& o = r.observables;
  label(out,
        fmt("left %.2f deg", o.left.angle / units::deg) + (o.left.valid ? "" : " (no fit)") +
            fmt(", right %.2f deg", o.right.angle / units::deg) +
            (o.right.valid ? "" : " (no fit)"),
        0);
  label(out,
        fmt("height %.1f mm", o.pile_height / units::mm) +
            fmt(", base %.1f mm", o.base_diameter / units::mm) +
            fmt(", stderr %.2f deg", o.angle_fit_stderr / units::deg),
        1);
  if (!o.warnings.empty())
    label(out, std::to_string(o.warnings.size()) + " warning(s): " + o.warnings[0], 2);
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
