#include "graintwin/twin/render_view.h"

#include <cmath>

#include "graintwin/core/error.h"

namespace graintwin::twin {

namespace {

constexpr double kPipeWall = 5e-3;  // m, base pipe wall thickness drawn around the base

// A deterministic grey in 0.09..0.19 for particle `id` (splitmix64 of the id).
vision::Rgb coalColour(std::int64_t id) {
  std::uint64_t z = static_cast<std::uint64_t>(id) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  const float v = 0.09f + 0.10f * static_cast<float>(z >> 40) / static_cast<float>(1 << 24);
  return {v, 0.97f * v, 0.93f * v};
}

}  // namespace

vision::RenderCamera renderCameraFor(const vision::CameraModel& camera,
                                     const ingest::CameraInfo& info,
                                     const std::string& manifest_source) {
  if (!camera.mapping.valid())
    GT_INPUT_ERROR((InputLocation{manifest_source, 0, 0, "camera.mm_per_px"}),
                   "the twin renders the simulation through the camera and needs its scale "
                   "(mm_per_px, px_per_mm or [camera.scale_reference])");
  if (!info.origin_px)
    GT_INPUT_ERROR((InputLocation{manifest_source, 0, 0, "camera.origin_px"}),
                   "the twin renders the simulation through the camera and needs origin_px: the "
                   "image point [u, v] of the pile axis on the base surface");
  const cv::Point2d origin((*info.origin_px)[0], (*info.origin_px)[1]);
  const double scale = camera.mapping.pxPerMetreAt(origin);  // px/m in the plane y = 0
  vision::RenderCamera c;
  c.width = info.width_px;
  c.height = info.height_px;
  c.up = {0, 0, 1};
  if (info.intrinsics.present) {
    const double f = info.intrinsics.fx, distance = f / scale;
    // The origin projects to (cx + f (0 - X) / D, cy + f Z / D) = origin_px.
    const double x = -(origin.x - info.intrinsics.cx) / scale;
    const double z = (origin.y - info.intrinsics.cy) / scale;
    c.position = {x, -distance, z};
    c.look_at = {x, 0, z};
    c.focal_px = f;
    c.cx = info.intrinsics.cx;
    c.cy = info.intrinsics.cy;
  } else {
    c.orthographic = true;
    c.ortho_px_per_m = scale;
    c.position = {0, -1, 0};
    c.look_at = {0, 0, 0};
    c.cx = origin.x;
    c.cy = origin.y;
  }
  return c;
}

vision::Walls slumpBaseWalls(double base_diameter, double fill_level) {
  vision::Walls w;
  const double r = 0.5 * base_diameter + kPipeWall;
  vision::WallCylinder pipe;
  pipe.base = {0, 0, -0.3};
  pipe.axis = {0, 0, 1};
  pipe.radius = r;
  pipe.length = 0.3;
  pipe.colour = {0.45f, 0.47f, 0.50f};
  w.cylinders.push_back(pipe);
  w.disks.push_back({{0, 0, fill_level}, {0, 0, 1}, r, 0, {0.12f, 0.12f, 0.12f}});
  return w;
}

cv::Mat renderSpheres(const SphereFrame& frame, const vision::Walls& walls,
                      const vision::RenderCamera& camera, bool base_only,
                      const vision::CameraEffects& effects, int supersample) {
  std::vector<Vec3> c;
  std::vector<double> r;
  std::vector<vision::Rgb> col;
  for (size_t i = 0; i < frame.centre.size(); ++i) {
    if (base_only && !frame.frozen[i]) continue;
    c.push_back(frame.centre[i]);
    r.push_back(frame.radius[i]);
    col.push_back(coalColour(frame.id[i]));
  }
  const vision::Lighting light;
  const cv::Mat linear = vision::renderSceneLinear({c, r, col}, walls, camera, light, supersample);
  return vision::applyCameraEffects(linear, effects);
}

}  // namespace graintwin::twin
