// Scenes of known geometry for the vision tests: piles made of spheres, the slump rig's camera,
// drums and hoppers. Everything in SI (m, rad); the tests convert to compare with the issue's
// accuracy figures.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/core/pile_profile.h"
#include "graintwin/core/vec3.h"
#include "graintwin/vision/render_effects.h"
#include "graintwin/vision/renderer.h"

namespace scenes {

using graintwin::Vec3;
using graintwin::vision::Rgb;

struct Spheres {
  std::vector<Vec3> centres;  // m
  std::vector<double> radii;  // m
  std::vector<Rgb> colours;   // -
  graintwin::vision::SphereArrays arrays() const { return {centres, radii, colours}; }
  void add(Vec3 c, double r, Rgb colour) {
    centres.push_back(c);
    radii.push_back(r);
    colours.push_back(colour);
  }
};

// A pile of spheres tangent (from inside) to a cone with apex (axis_x, 0, height): the left half
// (x < axis_x) slopes at left_angle, the right half at right_angle. Two layers, radii
// particle_radius * (1 +- 20 %), dark coal-like colours. Base at z = 0.
Spheres conePile(double left_angle, double right_angle, double height, double particle_radius,
                 unsigned seed, double axis_x = 0);

// Upper envelope of the spheres' silhouettes seen along y: h(x) = max z_i + sqrt(r_i^2 - dx^2).
graintwin::PileProfile envelope(const Spheres& s, double x0, double x1, double step);

// Camera of the slump tests: on the y axis at distance `distance`, height `height`, looking along
// +y, `px_per_m` in the plane y = 0 through the pile axis.
graintwin::vision::RenderCamera sideCamera(int width, int height_px, double px_per_m,
                                           double distance, double camera_height,
                                           double target_height_px_row);

// A bright backdrop board behind the rig (y = 0.25 m) and a light-grey base board (z = 0).
graintwin::vision::Walls slumpWalls();

// Renders with effects (linear -> effects -> 8-bit).
cv::Mat render(const Spheres& s, const graintwin::vision::Walls& walls,
               const graintwin::vision::RenderCamera& camera,
               const graintwin::vision::CameraEffects& effects, int supersample = 2);

// Root-mean-square difference of two profiles on the nodes of `measured` where either is > 0
// (the truth is linearly interpolated).
double profileRmse(const graintwin::PileProfile& measured, const graintwin::PileProfile& truth);

// A drum of inner radius R (axis along y, centre (0, 0, 0)) filled below a line through
// (0, 0, offset) inclined at `angle` (rises to +x for angle > 0). Three layers of spheres.
Spheres drumFill(double drum_radius, double angle, double offset, double particle_radius,
                 unsigned seed);
graintwin::vision::Walls drumWalls(double drum_radius);

}  // namespace scenes
