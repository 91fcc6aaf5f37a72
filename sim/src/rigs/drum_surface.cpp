#include "graintwin/sim/rigs/drum_surface.h"

#include <cmath>
#include <limits>
#include <set>

#include "graintwin/core/signal_filters.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTouch = 1.05;  // centres closer than this x (r_i + r_j) touch

std::vector<double> envelope(const SphereSet& s, const std::vector<double>& x) {
  std::vector<double> h(x.size(), kNaN);
  const double x0 = x.front(), step = x.size() > 1 ? x[1] - x[0] : 1;
  for (size_t i = 0; i < s.centre.size(); ++i) {
    const double r = s.radius[i], xc = s.centre[i].x;
    const auto lo = static_cast<long>(std::ceil((xc - r - x0) / step));
    const auto hi = static_cast<long>(std::floor((xc + r - x0) / step));
    for (long k = std::max(0L, lo); k <= std::min<long>(hi, static_cast<long>(x.size()) - 1); ++k) {
      const double dx = x[k] - xc;
      const double top = s.centre[i].z + std::sqrt(std::max(0.0, r * r - dx * dx));
      if (std::isnan(h[k]) || top > h[k]) h[k] = top;
    }
  }
  return h;
}

}  // namespace

void fitDrumSurface(DrumSurface& d, double chord_fraction) {
  d = DrumSurface{std::move(d.x), std::move(d.h)};
  long first = -1, last = -1;
  for (size_t k = 0; k < d.h.size(); ++k)
    if (!std::isnan(d.h[k])) {
      if (first < 0) first = static_cast<long>(k);
      last = static_cast<long>(k);
    }
  if (first < 0) return;
  const double xa = d.x[first], xb = d.x[last];
  d.fit_x_min = xa + 0.5 * (1 - chord_fraction) * (xb - xa);
  d.fit_x_max = xb - 0.5 * (1 - chord_fraction) * (xb - xa);
  std::vector<double> fx, fh;
  for (long k = first; k <= last; ++k)
    if (!std::isnan(d.h[k]) && d.x[k] >= d.fit_x_min && d.x[k] <= d.fit_x_max) {
      fx.push_back(d.x[k]);
      fh.push_back(d.h[k]);
    }
  d.points = static_cast<int>(fx.size());
  if (d.points < 3) return;
  const signals::LineFit fit = signals::fitLine(fx, fh, 0, fx.size());
  d.slope = fit.slope;
  d.angle = std::abs(std::atan(fit.slope));
  d.angle_stderr = fit.slope_stderr / (1 + fit.slope * fit.slope);
  d.rises_to_right = fit.slope > 0;
  d.valid = true;
}

DrumSurface measureDrumSurface(const SphereSet& spheres, double radius, double grid,
                               double chord_fraction) {
  DrumSurface d;
  const int cells = std::max(1, static_cast<int>(std::floor(2 * radius / grid)));
  const double start = -0.5 * cells * grid + 0.5 * grid;
  for (int k = 0; k < cells; ++k) d.x.push_back(start + k * grid);
  d.h = envelope(spheres, d.x);
  fitDrumSurface(d, chord_fraction);
  return d;
}

SphereSet bedSpheres(const SphereSet& s, double radius, double wall_gap,
                     const std::vector<std::int64_t>& body) {
  const size_t n = s.centre.size();
  const auto particle = [&](size_t i) {
    return body.empty() ? static_cast<std::int64_t>(i) : body[i];
  };
  std::set<std::int64_t> in_bed;
  for (size_t i = 0; i < n; ++i) {
    const Vec3& c = s.centre[i];
    bool keep = std::hypot(c.x, c.z) + s.radius[i] >= radius - wall_gap;
    for (size_t j = 0; j < n && !keep; ++j) {
      if (particle(j) == particle(i)) continue;
      const double reach = kTouch * (s.radius[i] + s.radius[j]);
      const Vec3 d = s.centre[j] - c;
      keep = dot(d, d) < reach * reach;
    }
    if (keep) in_bed.insert(particle(i));
  }
  SphereSet out;
  for (size_t i = 0; i < n; ++i) {
    if (!in_bed.contains(particle(i))) continue;
    out.centre.push_back(s.centre[i]);
    out.radius.push_back(s.radius[i]);
  }
  return out;
}

}  // namespace graintwin::sim::rigs
