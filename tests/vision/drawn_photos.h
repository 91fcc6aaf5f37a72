// Side photos of a pile drawn with OpenCV polygons (4x supersampled, averaged down), with what
// real lab photos show and the renderer's scenes do not: a base plate as dark as the pile, a
// base pipe under it, a camera roll, uneven light, noise. The geometry is exact: the flanks are
// straight lines at the given angles (with particle-sized bumps that average out).
#pragma once

#include <opencv2/core.hpp>

namespace drawn {

enum class Support { none, plate, pipe };

struct PilePhoto {
  int width = 800, height = 500;         // px
  double px_per_mm = 4;                  // px/mm
  double left_deg = 32, right_deg = 32;  // deg, flank angles
  double height_mm = 40;                 // mm, apex above the base
  double apex_x_mm = 0;                  // mm, apex from the image centre
  double base_row = 360;                 // px, row of the base under the image centre (no roll)
  Support support = Support::plate;      // what the pile stands on
  double plate_width_mm = 1e4;           // mm (default: wider than the image)
  double plate_mm = 12;                  // mm, plate thickness / pipe length below the base
  double roll_deg = 0;                   // deg, camera roll (the image turned about its centre)
  double pile_grey = 45, plate_grey = 45, backdrop_grey = 215;  // 0-255
  double light_gradient = 0;  // -, brightness falls by this fraction across the image
  double noise_sigma = 2;     // grey levels
  double bump_mm = 0.4;       // mm, amplitude of the flanks' particle-sized bumps
  unsigned seed = 1;          // noise
  bool drum = false;          // instead: a drum's charge (a disk cut by a tilted chord)
};

// The photo, 8-bit BGR.
cv::Mat pilePhoto(const PilePhoto& p);

}  // namespace drawn
