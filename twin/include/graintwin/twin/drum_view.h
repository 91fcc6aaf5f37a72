// The rotating drum seen through its glass end window (docs/twin.md, "Drum"): the GranuDrum
// backlights the drum, so a pixel is dark where any grain lies on its line of sight through
// the drum's depth. The twin renders each free-surface sample of the simulation as that
// silhouette (orthographic along the drum's axis: the window is a plane at a known scale, the
// lens' perspective over 20 mm of depth at the camera's distance is left out) and averages
// the samples the way the camera averages its frames: per pixel, the share of the samples in
// which it is covered, mapped between the photo's empty and powder grey levels.
#pragma once

#include <opencv2/core.hpp>

#include "graintwin/sim/rigs/pile_measure.h"

namespace graintwin::twin {

struct DrumView {
  cv::Size size;               // px, the photo's
  cv::Point2d centre;          // px, the drum's axis in the image
  double px_per_m = 0;         // px/m in the window's plane
  double radius_px = 0;        // px, the drum's inner radius in the image
  bool mirrored = false;       // the image's x is the drum frame's -x (viewed from behind)
  double empty_level = 245;    // grey (0-255) of the lit empty drum
  double material_level = 25;  // grey (0-255) of the powder
};

// Sums the samples' silhouettes; image() is their average.
class DrumViewAverage {
 public:
  explicit DrumViewAverage(const DrumView& view);
  // One sample: spheres in the drum frame (x horizontal, z up from the axis, y along it).
  void add(const sim::rigs::SphereSet& spheres);
  // Another average of the same view (a replicate's), sample-weighted.
  void merge(const DrumViewAverage& other);
  int samples() const { return samples_; }
  // 8-bit BGR: the averaged coverage between the two grey levels inside the drum, white
  // outside it, a dark rim line on the drum's wall (as the photo shows).
  cv::Mat image() const;

 private:
  DrumView view_;
  cv::Mat sum_;  // CV_32F, summed coverage (0..1 per sample)
  int samples_ = 0;
};

}  // namespace graintwin::twin
