// A recording frame by frame: the motion-onset event (release, gate opening) and per-frame
// observables (the pile, or the free surface in a hopper) as a time series.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "graintwin/vision/camera.h"
#include "graintwin/vision/frame_source.h"
#include "graintwin/vision/hopper.h"
#include "graintwin/vision/motion_onset.h"
#include "graintwin/vision/pile_image.h"

namespace graintwin::vision {

enum class VideoMode {
  onset,   // only the event frame
  pile,    // pile observables per frame
  hopper,  // free surface in the hopper per frame, drained angle on the last frame
};

struct VideoOptions {
  VideoMode mode = VideoMode::pile;  // what is measured per frame
  int every = 1;                     // -, measure every n-th frame (the onset uses all frames)
  int max_frames = 0;                // -, stop after this many frames (0 = all)
  PileImageOptions measurement;      // segmentation and fit settings
  MotionOnsetOptions onset;          // event detection settings
};

struct FrameObservation {
  int frame = 0;                   // -, 0-based index in the recording
  double time = 0;                 // s, frame / fps
  double changed_fraction = 0;     // -, fraction of pixels changed against the first frame
  bool measured = false;           // observables below are valid
  std::string status;              // "ok", "skipped" or why the frame was not measured
  PileObservables pile;            // pile mode (SI)
  double surface_mean_height = 0;  // m, hopper mode
  DrainedAngle drained;            // hopper mode
};

struct VideoAnalysis {
  std::vector<FrameObservation> frames;          // one per frame read, in order
  int onset_frame = -1;                          // -, first frame with motion (-1: none found)
  double onset_time = -1;                        // s, onset_frame / fps (-1: none)
  double fps = 0;                                // 1/s, frame rate used
  double noise_sigma = 0;                        // grey levels, noise of still frames
  std::optional<HopperImageResult> last_hopper;  // hopper mode: the last measured frame
  std::optional<PileImageResult> last_pile;      // pile mode: the last measured frame
  int last_measured_frame = -1;                  // -, index of that frame
};

// Reads `source` to the end. `fps` comes from the camera (manifest) or else from the container;
// a recording without either is an InputError. Frames are checked against camera.resolution.
VideoAnalysis analyseVideo(FrameSource& source, const CameraModel& camera,
                           const cv::Mat& background, const VideoOptions& options);

// One row per frame: frame, t_s, t_from_event_s, changed_fraction, status and the mode's
// observables in mm / deg (empty cells where a frame was not measured).
std::string videoTimeSeriesCsv(const VideoAnalysis& analysis, VideoMode mode);

}  // namespace graintwin::vision
