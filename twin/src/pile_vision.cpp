#include "graintwin/twin/pile_vision.h"

#include <cmath>

#include "graintwin/core/error.h"
#include "graintwin/vision/motion_onset.h"

namespace graintwin::twin {

vision::PileImageOptions pileOptions(bool have_background, const FlankWindow& window,
                                     double grid_step) {
  vision::PileImageOptions o;
  o.segmentation.method =
      have_background ? vision::SegmentationMethod::background : vision::SegmentationMethod::otsu;
  o.window = window;
  o.grid_step = grid_step;
  return o;
}

namespace {

// The index of the frame at `time` s on the recording's clock; InputError at `key` when that
// frame is missing (files.missing_frames) or outside the recording.
int indexAtTime(const ExperimentSource& e, double time, const std::string& key) {
  const long long offset = std::llround(time * e.camera.fps);
  const auto index = e.frameIndexAt(offset);
  if (!index)
    GT_INPUT_ERROR((InputLocation{e.record.manifest.source, 0, 0, key}),
                   "the release is at frame " +
                       std::to_string(e.record.frames.first_number + offset) +
                       ", which is not among the recording's frames (missing or outside it)");
  return static_cast<int>(*index);
}

}  // namespace

ReleaseFrame findReleaseFrame(const ExperimentSource& e) {
  const auto& ev = e.record.manifest.events;
  const int count = static_cast<int>(e.frameCount());
  ReleaseFrame r;
  const auto ingested = e.record.events.find("release_time_s");
  if (ev.release_frame && ingested != e.record.events.end()) {
    // ingest put the release frame on the sequence's clock (frame - first) / fps.
    r.source = "events.release_frame";
    r.frame = indexAtTime(e, ingested->second, r.source);
  } else if (ev.release_time) {
    r.source = "events.release_time_s";
    r.frame = indexAtTime(e, *ev.release_time, r.source);
  } else {
    vision::MotionOnsetDetector detector({}, e.camera.roi.value_or(cv::Rect()));
    for (int k = 0; k < count; ++k) detector.add(e.frame(k));
    r.frame = detector.onsetFrame();
    r.source = "motion onset";
    if (r.frame < 0)
      GT_INPUT_ERROR((InputLocation{e.record.manifest.source, 0, 0, "events.release_frame"}),
                     "no motion found in the frames (the recording needs still frames before the "
                     "release, or give events.release_frame)");
  }
  if (r.frame < 0 || r.frame >= count)
    GT_INPUT_ERROR((InputLocation{e.record.manifest.source, 0, 0, r.source}),
                   "the release frame " + std::to_string(r.frame) + " is outside the " +
                       std::to_string(count) + " frames");
  r.time = e.frameTime(size_t(r.frame));
  return r;
}

Segmentation renderedSegmentation(const ExperimentSource& e) {
  if (e.background.empty())
    return {"Otsu threshold", "as the recording, which has no background frame"};
  return {"background subtraction with the rendered empty rig",
          "as the recording, which has a background frame"};
}

vision::PileImageResult measurePile(const cv::Mat& image, const cv::Mat& background,
                                    const vision::CameraModel& camera,
                                    const vision::PileImageOptions& options,
                                    const std::string& what) {
  try {
    return vision::measurePileImage(image, background, camera, options);
  } catch (const InputError& err) {
    GT_INPUT_ERROR((InputLocation{what, 0, 0, ""}), std::string("vision: ") + err.what());
  }
}

}  // namespace graintwin::twin
