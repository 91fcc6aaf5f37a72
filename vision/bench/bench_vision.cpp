// bench_vision: milliseconds per 1920x1080 frame on one core for the per-frame work of a
// recording (segmentation by background subtraction, profile, flank fit; Otsu without a
// background; motion-onset update; drum surface). Figures, not pass/fail; target < 20 ms.
//   bench_vision [ITERATIONS] [background|otsu|onset|drum|stages]   (default: all but stages)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <numbers>
#include <random>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "graintwin/core/units.h"
#include "graintwin/vision/drum.h"
#include "graintwin/vision/motion_onset.h"
#include "graintwin/vision/pile_image.h"
#include "graintwin/vision/render_effects.h"
#include "graintwin/vision/renderer.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

struct Scene {
  std::vector<Vec3> c;
  std::vector<double> r;
  std::vector<Rgb> col;
};

// A 60 mm high, 35 deg cone of 2 mm spheres (surface shell only: that is all a camera sees).
Scene pile() {
  Scene s;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> j(-1, 1);
  const double a = 35 * units::deg, h = 0.06, rad = 1e-3;
  for (double sl = rad; sl < h / std::sin(a); sl += 1.5 * rad) {
    const double rho = sl * std::cos(a);
    const int n = std::max(1, int(2 * std::numbers::pi * rho / (1.5 * rad)));
    for (int k = 0; k < n; ++k) {
      const double phi = (k + 0.3 * j(rng)) * 2 * std::numbers::pi / n;
      const double rc = rho - rad * std::sin(a),
                   zc = std::max(rad, h - rho * std::tan(a) - rad * std::cos(a));
      if (rc < 0) continue;
      s.c.push_back({rc * std::cos(phi), rc * std::sin(phi), zc});
      s.r.push_back(rad * (1 + 0.2 * j(rng)));
      const float g = float(0.12 + 0.05 * j(rng));
      s.col.push_back({g, g, g});
    }
  }
  return s;
}

// Median and minimum wall-clock ms per call over `iterations` calls, and the median CPU time of
// this thread (what the call costs one core even when the machine is shared and the thread is
// descheduled; wall time then exceeds it).
struct Timing {
  double median = 0, min = 0, cpu = 0;
};

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

Timing msPerCall(int iterations, const std::function<void()>& f) {
  f();  // warm-up
  std::vector<double> wall, cpu;
  for (int i = 0; i < iterations; ++i) {
    const double c0 = threadCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    wall.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(threadCpuMs() - c0);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], wall.front(), cpu[cpu.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  const int iterations = argc > 1 ? std::atoi(argv[1]) : 30;
  const std::string only = argc > 2 ? argv[2] : "";
  auto wanted = [&](const char* name) { return only.empty() || only == name; };
  cv::setNumThreads(1);  // one core, as the target says
  RenderCamera cam;
  cam.width = 1920;
  cam.height = 1080;
  cam.position = {0, -1.0, 0.02};
  cam.look_at = {0, 0, 0.02};
  cam.focal_px = 8000;  // 0.125 mm/px at the pile axis
  cam.cy = 900 - 8000 * 0.02;
  Walls walls;
  walls.rects.push_back({{0, 0.25, 0.1}, {0.6, 0, 0}, {0, 0, 0.4}, {0.86f, 0.86f, 0.84f}});
  walls.rects.push_back({{0, 0, 0}, {0.6, 0, 0}, {0, 0.25, 0}, {0.62f, 0.62f, 0.64f}});
  const Scene s = pile();
  CameraEffects fx;
  fx.noise_sigma = 4.0 / 255;
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat photo =
      applyCameraEffects(renderSceneLinear({s.c, s.r, s.col}, walls, cam, {}, 1), fx);
  const auto t1 = std::chrono::steady_clock::now();
  fx.noise_seed = 2;
  const cv::Mat background = applyCameraEffects(renderSceneLinear({}, walls, cam, {}, 1), fx);
  std::printf("render 1920x1080, %zu spheres: %.0f ms (one-off, not part of the per-frame work)\n",
              s.c.size(), std::chrono::duration<double, std::milli>(t1 - t0).count());

  CameraModel camera;
  camera.mapping = PlaneMapping::fromScale(cam.pxPerMetreAtTarget());
  PileImageOptions bg_options;
  PileImageResult last;
  const Timing t_bg = !wanted("background") ? Timing{} : msPerCall(iterations, [&] {
    last = measurePileImage(photo, background, camera, bg_options);
  });
  std::printf(
      "pile, background subtraction:  cpu %6.2f  wall median %6.2f  min %6.2f ms/frame  (angle "
      "%.2f / %.2f deg, "
      "true 35)\n",
      t_bg.cpu, t_bg.median, t_bg.min, last.observables.left.angle / units::deg,
      last.observables.right.angle / units::deg);
  if (only == "stages") {
    Segmentation seg;
    const Timing a = msPerCall(
        iterations, [&] { seg = segmentMaterial(photo, background, bg_options.segmentation); });
    SegmentationOptions no_shadow = bg_options.segmentation;
    no_shadow.suppress_shadows = false;
    const Timing a2 =
        msPerCall(iterations, [&] { seg = segmentMaterial(photo, background, no_shadow); });
    Segmentation kept;
    const Timing b = msPerCall(iterations, [&] {
      kept = seg;
      kept.mask = seg.mask.clone();
      keepLargestComponent(kept);
    });
    const Timing c = msPerCall(iterations, [&] {
      (void)topEdge(kept);
      (void)bottomEdge(kept);
    });
    std::printf(
        "  stages (min ms): segment %.2f (without shadow test %.2f), largest region %.2f, edges "
        "%.2f\n",
        a.min, a2.min, b.min, c.min);
  }
  PileImageOptions otsu;
  otsu.segmentation.method = SegmentationMethod::otsu;
  const Timing t_otsu = !wanted("otsu") ? Timing{} : msPerCall(iterations, [&] {
    last = measurePileImage(photo, {}, camera, otsu);
  });
  std::printf(
      "pile, Otsu + illumination fit: cpu %6.2f  wall median %6.2f  min %6.2f ms/frame  (angle "
      "%.2f / %.2f deg)\n",
      t_otsu.cpu, t_otsu.median, t_otsu.min, last.observables.left.angle / units::deg,
      last.observables.right.angle / units::deg);
  MotionOnsetDetector onset;
  for (int i = 0; i < 4; ++i) onset.add(background);
  const Timing t_onset =
      !wanted("onset") ? Timing{} : msPerCall(iterations, [&] { onset.add(photo); });
  std::printf("motion-onset update:           cpu %6.2f  wall median %6.2f  min %6.2f ms/frame\n",
              t_onset.cpu, t_onset.median, t_onset.min);
  std::printf(
      "video frame (pile + onset):    cpu %6.2f  wall median %6.2f  min %6.2f ms/frame -> 1000 "
      "frames in %.1f s of CPU (target < 20 ms, < 30 s)\n",
      t_bg.cpu + t_onset.cpu, t_bg.median + t_onset.median, t_bg.min + t_onset.min,
      t_bg.cpu + t_onset.cpu);
  const DrumCircle circle{{960, 540}, 480};
  cv::Mat drum(1080, 1920, CV_8UC3, cv::Scalar(220, 220, 215));
  cv::circle(drum, {960, 540}, 540, cv::Scalar(70, 70, 75), 60);
  std::vector<cv::Point> poly;
  for (int k = 0; k <= 180; ++k) {
    const double t = std::numbers::pi * k / 180;
    poly.emplace_back(int(960 + 478 * std::cos(t)), int(540 + 478 * std::sin(t)));
  }
  cv::fillPoly(drum, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(40, 40, 40));
  DrumResult dr;
  const Timing t_drum = !wanted("drum")
                            ? Timing{}
                            : msPerCall(iterations, [&] { dr = measureDrum(drum, circle, 4000); });
  std::printf(
      "drum free surface:             cpu %6.2f  wall median %6.2f  min %6.2f ms/frame  (angle "
      "%.2f deg, true 0)\n",
      t_drum.cpu, t_drum.median, t_drum.min, dr.dynamic_angle / units::deg);
  return 0;
}
