// The same vision pipeline on both sides of a slump twin: the recording's frames and the
// simulation rendered through the recording's camera are measured with one set of options
// (background subtraction when the experiment has an empty-rig frame, Otsu otherwise), and the
// release frame is the manifest's or the first frame with motion (vision's detector).
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "graintwin/twin/experiment_source.h"
#include "graintwin/vision/pile_image.h"

namespace graintwin::twin {

// Measurement options for a recording with (or without) a background frame; the fit window and
// grid step are the rig's.
vision::PileImageOptions pileOptions(bool have_background, const FlankWindow& window,
                                     double grid_step);

struct ReleaseFrame {
  int frame = 0;       // -, 0-based index of the release frame
  double time = 0;     // s, on the camera clock (ExperimentSource::frameTime)
  std::string source;  // "events.release_frame", "events.release_time_s" or "motion onset"
};

// The release frame: events.release_frame, else events.release_time_s x fps, else the motion
// onset of the frames. Throws InputError (at the manifest's events) when none is found.
ReleaseFrame findReleaseFrame(const ExperimentSource& experiment);

// The segmentation of the simulation's rendered images: the recording's method, with the
// rendered empty rig as the background when the recording has one.
Segmentation renderedSegmentation(const ExperimentSource& experiment);

// measurePileImage() with `options`, errors and warnings naming `what` (a frame's file name or
// "rendered simulation at t = ...").
vision::PileImageResult measurePile(const cv::Mat& image, const cv::Mat& background,
                                    const vision::CameraModel& camera,
                                    const vision::PileImageOptions& options,
                                    const std::string& what);

}  // namespace graintwin::twin
