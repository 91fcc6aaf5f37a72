// render_slump_example OUTDIR: re-renders datasets/examples/slump-synthetic/frames/ (the pile after
// release, frame_0000.png, and the empty rig, background.png) with the exact geometry and render
// parameters listed in that folder's README.md. Deterministic: same output on every run.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>
#include <vector>

#include "graintwin/core/units.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/render_effects.h"
#include "graintwin/vision/renderer.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

constexpr double kParticleRadius = 2.0e-3;  // m, mean; radii vary +-20 %
constexpr double kAngle = 36.0;             // deg, both flanks
constexpr double kPileHeight = 0.054;       // m, cone apex above the granular base surface
constexpr double kBaseTop = 0.004;          // m, top of the frozen particle layer on the pipe
constexpr double kPipeRadius = 0.075;       // m, base pipe outer radius (150 mm O.D.)

struct Spheres {
  std::vector<Vec3> c;
  std::vector<double> r;
  std::vector<Rgb> col;
  void add(Vec3 p, double rad, Rgb colour) {
    c.push_back(p), r.push_back(rad), col.push_back(colour);
  }
};

Rgb coal(std::mt19937& rng) {
  std::uniform_real_distribution<float> g(0.09f, 0.19f);
  const float v = g(rng);
  return {v, 0.97f * v, 0.93f * v};
}

// The granular base: one layer of particles on the pipe's top face (z from 0 to kBaseTop).
void addBase(Spheres& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> j(-1, 1);
  const double d = 2 * kParticleRadius;
  for (double x = -kPipeRadius; x <= kPipeRadius; x += d)
    for (double y = -kPipeRadius; y <= kPipeRadius; y += d) {
      const double px = x + 0.2 * kParticleRadius * j(rng), py = y + 0.2 * kParticleRadius * j(rng);
      if (std::hypot(px, py) > kPipeRadius - kParticleRadius) continue;
      s.add({px, py, kParticleRadius}, kParticleRadius, coal(rng));
    }
}

// The pile: two shells of particles tangent to a cone of kAngle and kPileHeight on the base.
void addPile(Spheres& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> j(-1, 1);
  const double a = kAngle * units::deg, ds = 1.5 * kParticleRadius;
  for (int layer = 0; layer < 2; ++layer)
    for (double sl = 0.5 * ds * (1 + layer); sl < kPileHeight / std::sin(a); sl += ds) {
      const double rho = sl * std::cos(a);
      const int n = std::max(1, static_cast<int>(2 * std::numbers::pi * rho / ds));
      for (int k = 0; k < n; ++k) {
        const double phi = (k + 0.3 * j(rng)) * 2 * std::numbers::pi / n;
        const double rad = kParticleRadius * (1 + 0.2 * j(rng));
        const double inset = layer == 0 ? rad : 2.2 * kParticleRadius + rad;
        const double rc = rho - inset * std::sin(a);
        const double zc = std::max(
            kBaseTop + rad, kBaseTop + kPileHeight - rho * std::tan(a) - inset * std::cos(a));
        if (rc < 0 || rc > kPipeRadius - rad) continue;
        s.add({rc * std::cos(phi), rc * std::sin(phi), zc}, rad, coal(rng));
      }
    }
}

Walls rig() {
  Walls w;
  w.rects.push_back(
      {{0, 0.30, 0.05}, {0.8, 0, 0}, {0, 0, 0.5}, {0.88f, 0.88f, 0.86f}});  // backdrop
  WallCylinder pipe;  // the base pipe, 150 mm O.D., top face at z = 0
  pipe.base = {0, 0, -0.30};
  pipe.axis = {0, 0, 1};
  pipe.radius = kPipeRadius;
  pipe.length = 0.30;
  pipe.colour = {0.45f, 0.47f, 0.50f};
  w.cylinders.push_back(pipe);
  w.disks.push_back({{0, 0, 0}, {0, 0, 1}, kPipeRadius, 0, {0.12f, 0.12f, 0.12f}});
  return w;
}

RenderCamera camera() {
  RenderCamera c;  // 640 x 480, 0.5 mm/px in the plane of the pile axis
  c.width = 640;
  c.height = 480;
  c.position = {0, -1.5, 0.025};
  c.look_at = {0, 0, 0.025};
  c.focal_px = 3000;
  c.cx = 320;
  c.cy = 420 - 2000 * 0.025;  // the base pipe's top rim (z = 0) on row 420
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : ".";
  std::filesystem::create_directories(out);
  std::mt19937 rng(2026);
  Spheres base, pile;
  addBase(base, rng);
  pile = base;
  addPile(pile, rng);
  CameraEffects fx;
  fx.noise_sigma = 2.0 / 255;  // a clean lab camera; keeps the PNGs small
  fx.blur_sigma = 0.8;
  fx.illumination_gradient = 0.15;
  fx.gradient_angle = 0.5;
  fx.noise_seed = 1;
  const Lighting light;
  const cv::Mat photo = applyCameraEffects(
      renderSceneLinear({pile.c, pile.r, pile.col}, rig(), camera(), light, 3), fx);
  fx.noise_seed = 2;
  const cv::Mat background = applyCameraEffects(
      renderSceneLinear({base.c, base.r, base.col}, rig(), camera(), light, 3), fx);
  writeImageAtomically((out / "frame_0000.png").string(), photo);
  writeImageAtomically((out / "background.png").string(), background);
  std::printf(
      "wrote %s/frame_0000.png and background.png: %zu pile particles, %zu base particles\n",
      out.string().c_str(), pile.c.size() - base.c.size(), base.c.size());
  return 0;
}
