#include "graintwin/sim/rigs/pile_measure.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "graintwin/sim/simulation.h"

namespace graintwin::sim::rigs {

SphereSet pileSpheres(const Simulation& sim, double base_z) {
  const ParticleArrays& p = sim.particles();
  SphereSet s;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.inv_mass[i] == 0 || p.position[i].z <= base_z) continue;
    s.centre.push_back(p.position[i]);
    s.radius.push_back(p.radius[i]);
  }
  return s;
}

PileProfile sideViewProfile(const SphereSet& s, double base_z, double grid, bool along_y) {
  PileProfile out;
  if (s.centre.empty()) return out;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < s.centre.size(); ++i) {
    const double u = along_y ? s.centre[i].x : s.centre[i].y;
    lo = std::min(lo, u - s.radius[i]);
    hi = std::max(hi, u + s.radius[i]);
  }
  const long k0 = static_cast<long>(std::floor(lo / grid)),
             k1 = static_cast<long>(std::ceil(hi / grid));
  out.x.resize(k1 - k0 + 1);
  out.h.assign(out.x.size(), 0.0);
  for (size_t k = 0; k < out.x.size(); ++k) out.x[k] = (k0 + static_cast<long>(k)) * grid;
  for (size_t i = 0; i < s.centre.size(); ++i) {
    const double u = along_y ? s.centre[i].x : s.centre[i].y, r = s.radius[i];
    const long a = static_cast<long>(std::ceil((u - r) / grid)) - k0;
    const long b = static_cast<long>(std::floor((u + r) / grid)) - k0;
    for (long k = std::max(0L, a); k <= std::min<long>(b, out.x.size() - 1); ++k) {
      const double d = out.x[k] - u;
      const double top = s.centre[i].z + std::sqrt(std::max(0.0, r * r - d * d)) - base_z;
      out.h[k] = std::max(out.h[k], top);
    }
  }
  return out;
}

PileProfile radialProfile(const SphereSet& s, double ax, double ay, double base_z, double grid,
                          int sectors) {
  PileProfile out;
  double rmax = 0;
  for (size_t i = 0; i < s.centre.size(); ++i)
    rmax = std::max(rmax, std::hypot(s.centre[i].x - ax, s.centre[i].y - ay) + s.radius[i]);
  const size_t bins = static_cast<size_t>(std::floor(rmax / grid)) + 1;
  std::vector<double> top(bins * sectors, 0.0);
  const double pi = std::numbers::pi;
  for (size_t i = 0; i < s.centre.size(); ++i) {
    // Each sphere's silhouette in the radial direction, over the sectors its width spans.
    const double dx = s.centre[i].x - ax, dy = s.centre[i].y - ay, r = s.radius[i];
    const double rc = std::hypot(dx, dy);
    const double half = rc > r ? std::asin(r / rc) : pi;
    const double turn = (std::atan2(dy, dx) + pi) / (2 * pi) * sectors;
    const double width = half / (2 * pi) * sectors;
    const int s0 = static_cast<int>(std::floor(turn - width)),
              s1 = static_cast<int>(std::floor(turn + width));
    const long b0 = std::max(0L, static_cast<long>(std::floor((rc - r) / grid)));
    const long b1 = std::min<long>(bins - 1, static_cast<long>(std::floor((rc + r) / grid)));
    for (long b = b0; b <= b1; ++b) {
      const double d = (b + 0.5) * grid - rc;
      if (std::abs(d) > r) continue;
      const double h = s.centre[i].z + std::sqrt(r * r - d * d) - base_z;
      for (int k = s0; k <= std::min(s1, s0 + sectors - 1); ++k) {
        double& t = top[b * sectors + ((k % sectors) + sectors) % sectors];
        t = std::max(t, h);
      }
    }
  }
  for (size_t b = 0; b < bins; ++b) {
    double sum = 0;
    for (int k = 0; k < sectors; ++k) sum += top[b * sectors + k];
    out.x.push_back((b + 0.5) * grid);
    out.h.push_back(sum / sectors);
  }
  return out;
}

PileMeasurement measurePileOf(const SphereSet& s, double base_z, double grid,
                              const FlankWindow& window, int sectors) {
  PileMeasurement m;
  const PileProfile view_y = sideViewProfile(s, base_z, grid, true);
  m.side = measurePile(view_y, window);
  m.profile = view_y;
  for (double& x : m.profile.x) x -= m.side.axis_x;
  const PileProfile view_x = sideViewProfile(s, base_z, grid, false);
  m.axis_y = silhouetteAxis(view_x);
  m.radial = radialProfile(s, m.side.axis_x, m.axis_y, base_z, grid, sectors);
  return m;
}

}  // namespace graintwin::sim::rigs
