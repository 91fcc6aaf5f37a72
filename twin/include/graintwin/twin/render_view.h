// Rendering the simulated rig through the recording's camera, for the vision pipeline and the
// report's figures. The manifest gives no camera pose, so the twin derives it (docs/twin.md):
// a camera on the horizontal axis looking along +y at the vertical plane y = 0 through the
// pile axis, with
//  - the pixel scale in that plane (camera.mm_per_px, px_per_mm or a scale reference),
//  - camera.origin_px: the image point of the world origin (the pile axis on the base
//    surface, z = 0), required,
//  - with [camera.intrinsics]: a pinhole at distance D = fx / scale with principal point
//    (cx, cy), placed so the origin projects to origin_px; without: orthographic (telecentric).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/core/vec3.h"
#include "graintwin/ingest/manifest.h"
#include "graintwin/vision/camera.h"
#include "graintwin/vision/render_effects.h"
#include "graintwin/vision/renderer.h"

namespace graintwin::twin {

// Particles of one simulation state, as the renderer and the report need them.
struct SphereFrame {
  double time = 0;                // s, simulation time
  double time_after_release = 0;  // s, time - release time (negative before the release)
  std::vector<Vec3> centre;       // m
  std::vector<double> radius;     // m
  std::vector<std::int64_t> id;   // stable particle ids (for colours)
  std::vector<bool> frozen;       // part of the granular base (never moves)
};

// The render camera of the recording's camera model. Throws InputError (at camera.origin_px or
// the scale keys of `manifest_source`) when the scale or the origin is unknown.
vision::RenderCamera renderCameraFor(const vision::CameraModel& camera,
                                     const ingest::CameraInfo& info,
                                     const std::string& manifest_source);

// The slump rig's fixed parts a side camera sees: the base pipe (O.D. = base diameter + 2 x
// 5 mm wall, its rim at z = 0) with a dark disk at `fill_level` [m, <= 0] inside it (under the
// frozen grains' tops, so no light shows between them); the catch floor is below the view.
vision::Walls slumpBaseWalls(double base_diameter, double fill_level);

// Renders `frame` (every particle, or only the frozen base when `base_only`) with the lab's
// lighting and `effects` (none: a clean image). Colours: coal greys 0.09-0.19 chosen by id.
cv::Mat renderSpheres(const SphereFrame& frame, const vision::Walls& walls,
                      const vision::RenderCamera& camera, bool base_only,
                      const vision::CameraEffects& effects = {}, int supersample = 2);

}  // namespace graintwin::twin
