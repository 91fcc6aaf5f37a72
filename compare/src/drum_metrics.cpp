#include "graintwin/compare/drum_metrics.h"

#include <algorithm>
#include <cmath>

#include "graintwin/core/units.h"

namespace graintwin::compare {
namespace {

std::optional<Quantity> quantity(const std::optional<double>& v,
                                 const std::optional<double>& u = {}) {
  if (!v) return std::nullopt;
  return Quantity{*v, u};
}

// h of the simulation's surface at x by linear interpolation; NaN outside it.
double heightAt(const DrumData& s, double x) {
  const auto& xs = s.surface_x;
  if (xs.size() < 2 || x < xs.front() || x > xs.back()) return std::nan("");
  const auto it = std::upper_bound(xs.begin(), xs.end(), x);
  const size_t k = std::min<size_t>(std::max<ptrdiff_t>(it - xs.begin(), 1), xs.size() - 1);
  const double t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
  return s.surface_h[k - 1] + t * (s.surface_h[k] - s.surface_h[k - 1]);
}

// Aggregate initialisation, as metrics.cpp's makeMetric (GCC 12 -Wrestrict false positive).
Metric baseMetric(const char* key, const char* label, const char* unit, double scale,
                  double tolerance) {
  return Metric{
      key,          label,        unit,         scale,       0,         std::nullopt,
      std::nullopt, std::nullopt, "",           1,           tolerance, Verdict::not_judged,
      "",           std::nullopt, std::nullopt, std::nullopt};
}

}  // namespace

SurfaceRmse drumSurfaceRmse(const DrumData& e, const DrumData& s) {
  SurfaceRmse r;
  double sum = 0;
  for (size_t i = 0; i < e.surface_x.size(); ++i) {
    const double h = heightAt(s, e.surface_x[i]);
    if (std::isnan(h)) continue;
    sum += (h - e.surface_h[i]) * (h - e.surface_h[i]);
    ++r.points;
  }
  r.rmse = r.points > 0 ? std::sqrt(sum / double(r.points)) : 0;
  return r;
}

double drumAreaDisagreement(const DrumPhaseMask& e, const DrumPhaseMask& s) {
  if (e.width != s.width || e.height != s.height || e.pixel.size() != s.pixel.size() ||
      e.pixel.empty())
    return -1;
  size_t inside = 0, differ = 0;
  for (size_t k = 0; k < e.pixel.size(); ++k) {
    if (e.pixel[k] == 0 && s.pixel[k] == 0) continue;
    ++inside;
    if (e.pixel[k] != s.pixel[k]) ++differ;
  }
  return inside > 0 ? double(differ) / double(inside) : -1;
}

void appendDrumMetrics(std::vector<Metric>& out, const DrumData& e, const DrumData& s,
                       const Tolerances& t) {
  const double mm = 1 / units::mm, deg = 1 / units::deg;
  if (!e.surface_x.empty() && !s.surface_x.empty()) {
    const SurfaceRmse r = drumSurfaceRmse(e, s);
    Metric m = baseMetric("drum.surface_rmse_mm", "free surface RMSE (drum frame)", "mm", mm,
                          t.drum_surface_rmse);
    m.value = r.rmse;
    m.note =
        "sqrt(mean (h_sim - h_exp)^2) over " + std::to_string(r.points) + " points of the common x";
    if (e.surface_height_uncertainty > 0 || s.surface_height_uncertainty > 0)
      m.uncertainty = std::hypot(e.surface_height_uncertainty, s.surface_height_uncertainty);
    if (r.points >= 3)
      m.verdict = judgedVerdict(m);
    else
      m.note = "the two surfaces share fewer than 3 points";
    out.push_back(m);
  }
  const auto angle = [&](const char* key, const char* label, const std::optional<double>& a,
                         const std::optional<double>& b, const std::optional<double>& ua,
                         const std::optional<double>& ub) {
    if (auto m = absoluteDifference(key, label, quantity(a, ua), quantity(b, ub), "deg", deg,
                                    t.drum_angle))
      out.push_back(*m);
  };
  angle("drum.dynamic_angle_deg", "dynamic angle (middle half of the chord)", e.dynamic_angle,
        s.dynamic_angle, e.dynamic_angle_u, s.dynamic_angle_u);
  angle("drum.angle_upper_third_deg", "S-shape: angle over the raised third", e.angle_upper,
        s.angle_upper, e.angle_upper_u, s.angle_upper_u);
  angle("drum.angle_lower_third_deg", "S-shape: angle over the low third", e.angle_lower,
        s.angle_lower, e.angle_lower_u, s.angle_lower_u);
  if (auto m = absoluteDifference("drum.fill_fraction", "occupied share of the window",
                                  quantity(e.occupied_fraction, e.occupied_fraction_u),
                                  quantity(s.occupied_fraction, s.occupied_fraction_u), "%", 100,
                                  t.drum_area_disagreement))
    out.push_back(*m);
  if (e.mask && s.mask) {
    Metric m = baseMetric("drum.area_disagreement", "pixels that disagree (occupied area)", "%",
                          100, t.drum_area_disagreement);
    const double d = drumAreaDisagreement(*e.mask, *s.mask);
    m.note = "share of the pixels inside the drum whose class (empty, material) differs";
    if (d >= 0) {
      m.value = d;
      m.verdict = judgedVerdict(m);
    } else {
      m.note = "the two images differ in size: not compared";
    }
    out.push_back(m);
  }
}

}  // namespace graintwin::compare
