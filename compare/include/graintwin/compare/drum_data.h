// Rotating-drum observables of one side (docs/compare.md, "Drum"): the time-averaged free
// surface in the drum's frame, its dynamic angle and S-shape, and the image's pixel classes for
// the occupied-area comparison. Plain arrays: compare does not depend on OpenCV.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace graintwin::compare {

struct DrumPhaseMask {
  int width = 0, height = 0;        // px
  std::vector<std::uint8_t> pixel;  // row-major: 0 outside the drum, 1 empty, 2 material
};

struct DrumData {
  std::vector<double> surface_x;          // m, drum frame: from the axis, to the right in the image
                                          //   (increasing)
  std::vector<double> surface_h;          // m, drum frame: up from the axis, one per surface_x
  std::optional<double> dynamic_angle;    // rad, line fit over the middle half of the chord
  std::optional<double> dynamic_angle_u;  // rad, its one standard uncertainty
  std::optional<double> angle_upper;      // rad, fit over the chord's raised third
  std::optional<double> angle_upper_u;    // rad, its one standard uncertainty
  std::optional<double> angle_lower;      // rad, fit over the chord's low third
  std::optional<double> angle_lower_u;    // rad, its one standard uncertainty
  std::optional<double> occupied_fraction;    // -, material share of the drum's window
  std::optional<double> occupied_fraction_u;  // -, its one standard uncertainty
  double surface_height_uncertainty = 0;      // m, of each surface sample (one pixel)
  std::optional<DrumPhaseMask> mask;          // the image's pixel classes
};

}  // namespace graintwin::compare
