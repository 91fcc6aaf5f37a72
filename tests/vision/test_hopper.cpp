// Hopper: the drained angle of the material left on the flat base (crater flanks, same fit
// window as a pile) and the free-surface height inside the hopper.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "graintwin/core/units.h"
#include "graintwin/vision/hopper.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/video_analysis.h"
#include "scenes.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

constexpr double kPxPerM = 4000;
constexpr double kHalfWidth = 0.060;  // m, hopper walls at x = +-60 mm
constexpr double kOpening = 0.020;    // m, half width of the outlet

// Material between the walls below the surface z = surface(x), two layers near y = 0.
template <class Surface>
scenes::Spheres fill(Surface surface, double r, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> j(-1, 1);
  scenes::Spheres s;
  const double d = 2 * r;
  for (int layer = 0; layer < 2; ++layer) {
    int row = 0;
    for (double z = r; z < 0.1; z += 0.866 * d, ++row)
      for (double x = -kHalfWidth + r + (row % 2) * r + layer * 0.66 * r; x < kHalfWidth - r;
           x += d) {
        const double rr = r * (1 + 0.1 * j(rng));
        const double px = x + 0.1 * r * j(rng);
        if (std::abs(px) > kHalfWidth - rr) continue;
        if (z + rr > surface(px)) continue;
        const float g = 0.1f + 0.08f * float(0.5 + 0.5 * j(rng));
        s.add({px, layer * 1.7 * r, z}, rr, {g, g, g});
      }
  }
  return s;
}

// A row of spheres tangent from below to the surface z = slope (|x| - opening) (like a real
// flank, not a lattice's staircase), on both sides.
void addTangentRow(scenes::Spheres& s, double slope, double r, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> j(-1, 1);
  const double c = 1 / std::sqrt(1 + slope * slope), sn = slope * c;  // cos, sin of the angle
  for (int side : {-1, 1})
    for (double along = 0.5 * r; along * c < kHalfWidth - kOpening - r; along += 1.5 * r) {
      const double rr = r * (1 + 0.15 * j(rng));
      const double xs = kOpening + along * c, zs = along * sn;  // surface point (right side)
      const double xc = xs + rr * sn, zc = std::max(rr, zs - rr * c);
      if (xc > kHalfWidth - rr) continue;
      s.add({side * xc, 0.5 * r * j(rng), zc}, rr, {0.15f, 0.15f, 0.15f});
    }
}

Walls hopperWalls() {
  Walls w = scenes::slumpWalls();
  for (int side : {-1, 1})
    w.rects.push_back({{side * (kHalfWidth + 0.001), 0.0, 0.1},
                       {0, 0.05, 0},
                       {0, 0, 0.1},
                       {0.7f, 0.8f, 0.85f},
                       {},
                       0,
                       0.3});
  return w;
}

CameraModel hopperCamera() {
  CameraModel m;
  m.mapping = PlaneMapping::fromScale(kPxPerM);
  // Region of interest: the interior between the walls (columns of x = -58 .. 58 mm).
  m.roi = cv::Rect(300 - 232, 10, 464, 280);
  return m;
}

}  // namespace

TEST_CASE("drained angle of the material left on the flat base within 0.5 deg",
          "[vision][hopper]") {
  const RenderCamera cam = scenes::sideCamera(600, 300, kPxPerM, 1.0, 0.010, 270);
  for (double angle_deg : {33.0, 40.0}) {
    const double t = std::tan(angle_deg * units::deg);
    auto surface = [&](double x) { return std::max(0.0, (std::abs(x) - kOpening) * t); };
    scenes::Spheres left = fill(surface, 1e-3, unsigned(angle_deg));
    addTangentRow(left, t, 1e-3, 5);
    CameraEffects fx;
    fx.noise_sigma = 5.0 / 255;
    const cv::Mat photo = scenes::render(left, hopperWalls(), cam, fx);
    fx.noise_seed = 77;
    const cv::Mat background = scenes::render({}, hopperWalls(), cam, fx);
    const HopperImageResult r = measureHopperImage(photo, background, hopperCamera(), {});
    std::printf("drained angle %.3f deg (true %.1f), left %.3f right %.3f, stderr %.3f\n",
                r.drained.angle / units::deg, angle_deg, r.drained.left.angle / units::deg,
                r.drained.right.angle / units::deg, r.drained.angle_stderr / units::deg);
    REQUIRE(r.drained.left.valid);
    REQUIRE(r.drained.right.valid);
    CHECK(std::abs(r.drained.left.angle / units::deg - angle_deg) <= 0.5);
    CHECK(std::abs(r.drained.right.angle / units::deg - angle_deg) <= 0.5);
    CHECK(std::abs(r.drained.axis_x) < 2e-3 + std::abs(r.surface.x.front() + r.surface.x.back()));
    // Crater depth: the material at the walls, (60 - 20) mm x tan(angle), spheres' tops below.
    CHECK(r.drained.crater_depth == Approx(0.040 * t).margin(2.5e-3));
  }
}

TEST_CASE("free surface height in the hopper (one frame of a discharge)", "[vision][hopper]") {
  const RenderCamera cam = scenes::sideCamera(600, 300, kPxPerM, 1.0, 0.010, 270);
  const double level = 0.045;
  auto surface = [&](double) { return level; };
  const scenes::Spheres full = fill(surface, 1e-3, 3);
  const cv::Mat photo = scenes::render(full, hopperWalls(), cam, {});
  const cv::Mat background = scenes::render({}, hopperWalls(), cam, {});
  const HopperImageResult r = measureHopperImage(photo, background, hopperCamera(), {});
  const PileProfile truth = scenes::envelope(full, -0.055, 0.055, 0.25e-3);
  double mean = 0;
  for (double h : truth.h) mean += h / truth.size();
  std::printf("hopper surface: mean %.2f mm (envelope %.2f mm)\n", r.mean_height / units::mm,
              mean / units::mm);
  CHECK(r.mean_height == Approx(mean).margin(0.5e-3));
  // A flat surface has no crater: the drained fit says so instead of giving an angle.
  CHECK((!r.drained.left.valid || !r.drained.right.valid || !r.drained.warnings.empty() ||
         r.drained.angle < 5 * units::deg));
}

TEST_CASE("free surface over time from a hopper recording (video mode hopper)",
          "[vision][hopper][video]") {
  const RenderCamera cam = scenes::sideCamera(600, 300, kPxPerM, 1.0, 0.010, 270);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("graintwin_vision_hopper_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const double levels[] = {0.050, 0.050, 0.050, 0.050, 0.044, 0.036, 0.027};
  std::vector<double> truth;
  for (int i = 0; i < 7; ++i) {
    const double level = levels[i];
    // Still material before the gate opens (same packing), new packings as it drains.
    const scenes::Spheres fillNow = fill([&](double) { return level; }, 1e-3, i < 4 ? 40 : 40 + i);
    CameraEffects fx;
    fx.noise_sigma = 3.0 / 255;
    fx.noise_seed = 500 + i;
    char name[32];
    std::snprintf(name, sizeof name, "h_%02d.png", i);
    writeImageAtomically((dir / name).string(), scenes::render(fillNow, hopperWalls(), cam, fx, 1));
    const PileProfile env = scenes::envelope(fillNow, -0.055, 0.055, 0.25e-3);
    double mean = 0;
    for (double h : env.h) mean += h / env.size();
    truth.push_back(mean);
  }
  const cv::Mat background = scenes::render({}, hopperWalls(), cam, {}, 1);
  FrameSource src((dir / "h_%02d.png").string());
  CameraModel camera = hopperCamera();
  camera.fps = 200;
  VideoOptions o;
  o.mode = VideoMode::hopper;
  const VideoAnalysis a = analyseVideo(src, camera, background, o);
  REQUIRE(a.frames.size() == 7);
  for (int i = 0; i < 7; ++i) {
    REQUIRE(a.frames[i].measured);
    std::printf("hopper frame %d: mean surface %.2f mm (envelope %.2f mm)\n", i,
                a.frames[i].surface_mean_height / units::mm, truth[i] / units::mm);
    CHECK(a.frames[i].surface_mean_height == Approx(truth[i]).margin(0.75e-3));
  }
  // The level starts to fall at frame 4: that is the gate opening seen by the camera.
  CHECK(std::abs(a.onset_frame - 4) <= 1);
  const std::string csv = videoTimeSeriesCsv(a, VideoMode::hopper);
  CHECK(csv.find("mean_surface_height_mm,drained_angle_deg") != std::string::npos);
}
