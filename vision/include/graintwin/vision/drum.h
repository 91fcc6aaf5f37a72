// Rotating drum seen along its axis: the drum circle, the material's free surface inside it and
// the dynamic angle (line fit over the middle 50 % of the chord, observables.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/vision/line_fit.h"
#include "graintwin/vision/plane_mapping.h"

namespace graintwin::vision {

struct DrumCircle {
  cv::Point2d centre;  // px
  double radius = 0;   // px, inner radius of the drum (where material can be)
};

// Finds the drum as the strongest circle (Hough gradient) with a radius in [min_radius,
// max_radius] px, its centre refined by a circle through the drum's outer edge (360 rays).
// Throws InputError when none is found.
DrumCircle findDrumCircle(const cv::Mat& image, double min_radius, double max_radius);

// The drum with no radius given: a drum seen along its axis fills most of the frame, so the
// radius is searched between a quarter and just over half of the image's shorter side.
DrumCircle findDrumCircle(const cv::Mat& image);

struct DrumOptions {
  double inner_margin = 0.06;   // -, fraction of the radius ignored next to the drum wall
  double chord_fraction = 0.5;  // -, middle part of the chord used by the fit (observables.md)
  double smooth_sigma = 2.0;    // px, vertical smoothing before the 50 % crossing
  bool material_darker = true;  // the material is darker than the empty drum
};

struct DrumResult {
  DrumCircle circle;                    // px
  std::vector<cv::Point2d> surface_px;  // px, free-surface points (one per column)
  std::vector<double> surface_x;        // m, drum frame: from the centre, to the right
  std::vector<double> surface_h;        // m, drum frame: from the centre, up
  double dynamic_angle = 0;             // rad, magnitude of the surface's inclination
  double dynamic_angle_stderr = 0;      // rad
  bool rises_to_right = false;          // the surface rises towards +x
  LineFit fit;                          // fit over the middle of the chord (x, h in m)
  // The S-shape: line fits over the chord's third at the raised end (upper) and at the low end
  // (lower); invalid when a third holds fewer than 3 points.
  LineFit fit_upper, fit_lower;                // x, h in m
  double angle_upper = 0, angle_lower = 0;     // rad, magnitudes of the two thirds' inclination
  double occupied_fraction = 0;                // -, material pixels / pixels inside the margin
  double fit_x_min = 0, fit_x_max = 0;         // m, extent of the fitted points
  double empty_level = 0, material_level = 0;  // grey levels (0-255) of the two phases
  std::vector<std::string> warnings;           // poor fit, short chord, few points
};

// Works on single frames and on time averages of many frames (the surface is then a grey band
// whose 50 % level is taken). `px_per_m` converts to metres (the mapping's local scale).
DrumResult measureDrum(const cv::Mat& image, const DrumCircle& circle, double px_per_m,
                       const DrumOptions& options = {});

// Pixel classes of a measured drum image, CV_8U of the image's size: 0 outside the drum (or in
// the margin next to its wall), 1 empty, 2 material, split at the 50 % level between the
// result's two phase levels (after the same vertical smoothing as measureDrum).
cv::Mat drumPhaseMask(const cv::Mat& image, const DrumResult& result,
                      const DrumOptions& options = {});

}  // namespace graintwin::vision
