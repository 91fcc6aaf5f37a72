#include "scenes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace scenes {

using namespace graintwin;
using namespace graintwin::vision;

namespace {
constexpr double kPi = std::numbers::pi;

Rgb coal(std::mt19937& rng) {
  std::uniform_real_distribution<float> g(0.10f, 0.20f);
  const float v = g(rng);
  return {v, v * 0.97f, v * 0.93f};
}
}  // namespace

Spheres conePile(double left_angle, double right_angle, double height, double particle_radius,
                 unsigned seed, double axis_x) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  Spheres s;
  for (int layer = 0; layer < 2; ++layer) {
    for (int side = 0; side < 2; ++side) {
      const double angle = side == 0 ? left_angle : right_angle;
      const double slant = height / std::sin(angle);
      const double ds = 1.5 * particle_radius;
      for (double sl = 0.5 * ds + layer * 0.5 * ds; sl < slant; sl += ds) {
        const double rho = sl * std::cos(angle);
        // Half a ring: azimuths with cos(phi) < 0 on the left side, > 0 on the right.
        const int n = std::max(1, static_cast<int>(std::ceil(kPi * rho / ds)));
        const double phase = jitter(rng) * kPi;
        for (int k = 0; k < n; ++k) {
          const double phi =
              (side == 0 ? 0.5 * kPi : -0.5 * kPi) + (k + 0.5 + 0.3 * phase / kPi) * kPi / n;
          const double r = particle_radius * (1.0 + 0.2 * jitter(rng));
          const double inset = layer == 0 ? r : 2.2 * particle_radius + r;
          // Surface point and inward normal of the cone z = height - rho tan(angle).
          const double zs = height - rho * std::tan(angle);
          double rc = rho - inset * std::sin(angle);
          double zc = zs - inset * std::cos(angle);
          if (rc < 0) continue;
          zc = std::max(zc, r);
          const double cx = axis_x + rc * std::cos(phi), cy = rc * std::sin(phi);
          if ((side == 0) != (cx < axis_x)) continue;
          s.add({cx, cy, zc}, r, coal(rng));
        }
      }
    }
  }
  return s;
}

PileProfile envelope(const Spheres& s, double x0, double x1, double step) {
  PileProfile p;
  for (double x = x0; x <= x1 + 1e-12; x += step) {
    double h = 0;
    for (size_t i = 0; i < s.centres.size(); ++i) {
      const double dx = x - s.centres[i].x, r = s.radii[i];
      if (std::abs(dx) < r) h = std::max(h, s.centres[i].z + std::sqrt(r * r - dx * dx));
    }
    p.x.push_back(x);
    p.h.push_back(h);
  }
  return p;
}

RenderCamera sideCamera(int width, int height_px, double px_per_m, double distance,
                        double camera_height, double base_row) {
  RenderCamera c;
  c.width = width;
  c.height = height_px;
  c.position = {0, -distance, camera_height};
  c.look_at = {0, 0, camera_height};
  c.focal_px = px_per_m * distance;
  c.cy = base_row - px_per_m * camera_height;
  return c;
}

Walls slumpWalls() {
  Walls w;
  w.rects.push_back({{0, 0.25, 0.1}, {0.6, 0, 0}, {0, 0, 0.4}, {0.86f, 0.86f, 0.84f}});
  w.rects.push_back({{0, 0, 0}, {0.6, 0, 0}, {0, 0.25, 0}, {0.62f, 0.62f, 0.64f}});
  return w;
}

cv::Mat render(const Spheres& s, const Walls& walls, const RenderCamera& camera,
               const CameraEffects& effects, int supersample) {
  Lighting light;
  return applyCameraEffects(renderSceneLinear(s.arrays(), walls, camera, light, supersample),
                            effects);
}

double profileRmse(const PileProfile& measured, const PileProfile& truth) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < measured.size(); ++i) {
    const double x = measured.x[i];
    if (x < truth.x.front() || x > truth.x.back()) continue;
    const auto it = std::lower_bound(truth.x.begin(), truth.x.end(), x);
    const size_t j = std::max<size_t>(1, it - truth.x.begin());
    const double t = (x - truth.x[j - 1]) / (truth.x[j] - truth.x[j - 1]);
    const double h = truth.h[j - 1] + t * (truth.h[j] - truth.h[j - 1]);
    if (h <= 0 && measured.h[i] <= 0) continue;
    sum += (measured.h[i] - h) * (measured.h[i] - h);
    ++n;
  }
  return n ? std::sqrt(sum / n) : 1e9;
}

Spheres drumFill(double drum_radius, double angle, double offset, double particle_radius,
                 unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  Spheres s;
  const double d = 2 * particle_radius;
  const double slope = std::tan(angle);
  for (int layer = 0; layer < 3; ++layer) {
    const double y = particle_radius + layer * 1.7 * particle_radius;
    const double shift = layer * 0.33 * d;
    int row = 0;
    for (double z = -drum_radius; z < drum_radius; z += d * 0.866, ++row) {
      for (double x = -drum_radius + shift + (row % 2) * 0.5 * d; x < drum_radius; x += d) {
        const double r = particle_radius * (1 + 0.1 * jitter(rng));
        const double px = x + 0.15 * particle_radius * jitter(rng);
        const double pz = z + 0.15 * particle_radius * jitter(rng);
        if (std::hypot(px, pz) > drum_radius - r) continue;
        if (pz + r > offset + slope * px) continue;
        s.add({px, y, pz}, r, coal(rng));
      }
    }
  }
  return s;
}

Walls drumWalls(double drum_radius) {
  Walls w;
  w.disks.push_back({{0, 0.05, 0}, {0, 1, 0}, drum_radius * 1.01, 0, {0.85f, 0.85f, 0.82f}});
  w.disks.push_back(
      {{0, -0.0005, 0}, {0, 1, 0}, drum_radius * 1.2, drum_radius, {0.3f, 0.3f, 0.32f}});
  return w;
}

}  // namespace scenes
