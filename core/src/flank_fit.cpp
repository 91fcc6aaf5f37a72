#include <algorithm>
#include <cmath>
#include <numbers>

#include "graintwin/core/error.h"
#include "graintwin/core/pile_profile.h"

namespace graintwin {

FlankFit fitFlank(const PileProfile& profile, double axis_x, double pile_height, bool left,
                  const FlankWindow& window) {
  GT_ASSERT(profile.x.size() == profile.h.size());
  const double lo = window.low * pile_height;
  const double hi = window.high * pile_height;
  double n = 0, sx = 0, sy = 0;
  FlankFit fit;
  fit.x_min = std::numeric_limits<double>::infinity();
  fit.x_max = -fit.x_min;
  auto selected = [&](size_t i) {
    const bool side = left ? profile.x[i] < axis_x : profile.x[i] > axis_x;
    return side && profile.h[i] >= lo && profile.h[i] <= hi;
  };
  for (size_t i = 0; i < profile.size(); ++i) {
    if (!selected(i)) continue;
    n += 1;
    sx += profile.x[i];
    sy += profile.h[i];
    fit.x_min = std::min(fit.x_min, profile.x[i]);
    fit.x_max = std::max(fit.x_max, profile.x[i]);
  }
  fit.points = static_cast<int>(n);
  if (n < 3) return fit;
  // Centred sums for numerical stability.
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < profile.size(); ++i) {
    if (!selected(i)) continue;
    const double dx = profile.x[i] - mx, dy = profile.h[i] - my;
    sxx += dx * dx;
    sxy += dx * dy;
  }
  if (sxx <= 0) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  double ssr = 0;
  for (size_t i = 0; i < profile.size(); ++i) {
    if (!selected(i)) continue;
    const double r = profile.h[i] - (fit.intercept + fit.slope * profile.x[i]);
    ssr += r * r;
  }
  const double slope_stderr = std::sqrt(ssr / (n - 2) / sxx);
  // d(atan s)/ds = 1 / (1 + s^2)
  fit.angle = std::atan(std::abs(fit.slope));
  fit.angle_stderr = slope_stderr / (1.0 + fit.slope * fit.slope);
  // A flank that slopes the wrong way (rising away from the axis) is not a pile flank.
  fit.valid = left ? fit.slope > 0 : fit.slope < 0;
  return fit;
}

PileObservables measurePile(const PileProfile& profile, const FlankWindow& window) {
  GT_ASSERT(profile.x.size() == profile.h.size());
  GT_ASSERT(window.low >= 0 && window.low < window.high && window.high <= 1);
  PileObservables obs;
  if (profile.empty()) {
    obs.warnings.push_back("empty profile");
    return obs;
  }
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  for (size_t i = 0; i < profile.size(); ++i) {
    obs.pile_height = std::max(obs.pile_height, profile.h[i]);
    if (profile.h[i] > 0) {
      xmin = std::min(xmin, profile.x[i]);
      xmax = std::max(xmax, profile.x[i]);
    }
  }
  if (obs.pile_height <= 0) {
    obs.warnings.push_back("no material above the base");
    return obs;
  }
  obs.base_diameter = xmax - xmin;
  obs.axis_x = silhouetteAxis(profile);
  obs.left = fitFlank(profile, obs.axis_x, obs.pile_height, true, window);
  obs.right = fitFlank(profile, obs.axis_x, obs.pile_height, false, window);
  for (const auto* f : {&obs.left, &obs.right}) {
    const char* side = f == &obs.left ? "left" : "right";
    if (!f->valid)
      obs.warnings.push_back(std::string(side) + " flank: no valid line fit (" +
                             std::to_string(f->points) + " points in the window)");
    else if (f->angle_stderr > 2.0 * std::numbers::pi / 180.0)
      obs.warnings.push_back(std::string(side) + " flank: poor fit, standard error above 2 deg");
  }
  obs.angle_of_repose = 0.5 * (obs.left.angle + obs.right.angle);
  obs.angle_fit_stderr =
      0.5 * std::sqrt(obs.left.angle_stderr * obs.left.angle_stderr +
                      obs.right.angle_stderr * obs.right.angle_stderr);
  return obs;
}

}  // namespace graintwin
