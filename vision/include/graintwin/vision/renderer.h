// A small ray-casting renderer for synthetic recordings: spheres (positions, radii, colours) and
// the rig's walls as simple shapes, seen by a perspective or orthographic camera, Lambert
// lighting, then the camera effects of render_effects.h. World frame: metres, z up.
// The simulator hands it plain arrays, so vision never depends on sim.
#pragma once

#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/core/vec3.h"

namespace graintwin::vision {

struct Rgb {
  float r = 0, g = 0, b = 0;  // -, diffuse reflectance per channel, 0..1
};

// Spheres as structure of arrays; all three the same length.
struct SphereArrays {
  std::span<const Vec3> centres;  // m
  std::span<const double> radii;  // m
  std::span<const Rgb> colours;   // -, one per sphere (or a single entry for all)
};

// A flat parallelogram: centre +- half_u +- half_v. With checker_size > 0 it is a checkerboard
// of `colour` and `colour2` squares (for calibration targets), the first square at the corner
// centre - half_u - half_v.
struct WallRect {
  Vec3 centre;          // m
  Vec3 half_u, half_v;  // m, half edge vectors (need not be unit)
  Rgb colour{0.8f, 0.8f, 0.8f};
  Rgb colour2{0.05f, 0.05f, 0.05f};
  double checker_size = 0;  // m, square side of a checkerboard texture (0 = plain)
  double opacity = 1;       // -, 1 opaque; < 1 blends like perspex
};

// A disk or annulus (inner_radius > 0) in the plane through `centre` normal to `normal`.
struct WallDisk {
  Vec3 centre;              // m
  Vec3 normal{0, 0, 1};     // -, need not be unit
  double radius = 0;        // m
  double inner_radius = 0;  // m
  Rgb colour{0.8f, 0.8f, 0.8f};
  double opacity = 1;  // -
};

// An open tube (both faces drawn) from `base` along `axis` over `length`; `arc_from`..`arc_to`
// (rad, about the axis from the reference direction `ref`) keeps part of it, e.g. a tube half.
struct WallCylinder {
  Vec3 base;           // m, centre of one end
  Vec3 axis{0, 0, 1};  // -, need not be unit
  Vec3 ref{1, 0, 0};   // -, direction of arc angle 0 (projected normal to the axis)
  double radius = 0;   // m
  double length = 0;   // m
  double arc_from = -1e9, arc_to = 1e9;  // rad, kept arc (default: full circle)
  Rgb colour{0.8f, 0.8f, 0.8f};
  double opacity = 1;  // -
};

struct Walls {
  std::vector<WallRect> rects;          // m, flat walls, boards, checkerboards
  std::vector<WallDisk> disks;          // m, base plates, drum end walls, rings
  std::vector<WallCylinder> cylinders;  // m, tubes, tube halves, base pipes
};

struct RenderCamera {
  int width = 640, height = 480;  // px
  Vec3 position{0, -1, 0};        // m
  Vec3 look_at{0, 0, 0};          // m
  Vec3 up{0, 0, 1};               // -, world direction that appears up
  double focal_px = 1000;         // px, perspective: focal length in pixels
  bool orthographic = false;      // telecentric: parallel rays
  double ortho_px_per_m = 4000;   // px/m, orthographic scale
  double cx = -1, cy = -1;        // px, principal point (-1 = image centre)
  // Pixels per metre in the plane through look_at facing the camera.
  double pxPerMetreAtTarget() const;
  // Pixel of a world point (perspective or orthographic); behind the camera -> (-1e9, -1e9).
  cv::Point2d project(const Vec3& world) const;
};

struct Lighting {
  Vec3 direction{-0.3, -1.0, 0.6};      // -, towards the light (need not be unit)
  double ambient = 0.35;                // -, fraction of light without direction
  double diffuse = 0.75;                // -, Lambert term weight
  Rgb background{0.92f, 0.92f, 0.90f};  // -, colour where rays hit nothing
};

// Renders to an 8-bit BGR image, anti-aliased by `supersample` x `supersample` rays per pixel.
cv::Mat renderScene(const SphereArrays& spheres, const Walls& walls, const RenderCamera& camera,
                    const Lighting& lighting = {}, int supersample = 2);
// The same in linear floating point (CV_32FC3, BGR, 0..1), before any effect is applied.
cv::Mat renderSceneLinear(const SphereArrays& spheres, const Walls& walls,
                          const RenderCamera& camera, const Lighting& lighting, int supersample);

}  // namespace graintwin::vision
