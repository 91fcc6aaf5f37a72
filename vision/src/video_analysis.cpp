#include "graintwin/vision/video_analysis.h"

#include <cstdio>
#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/undistorter.h"
#include "input_location.h"
#include "require_scale.h"

namespace graintwin::vision {
namespace {

void measureFrame(FrameObservation& o, const cv::Mat& frame, const cv::Mat& background,
                  const CameraModel& camera, const VideoOptions& options, VideoAnalysis& out) {
  try {
    if (options.mode == VideoMode::pile) {
      PileImageResult r = measurePileImage(frame, background, camera, options.measurement);
      o.pile = r.observables;
      out.last_pile = std::move(r);
    } else {
      HopperImageResult h = measureHopperImage(frame, background, camera, options.measurement);
      o.surface_mean_height = h.mean_height;
      o.drained = h.drained;
      out.last_hopper = std::move(h);
    }
    o.measured = true;
    out.last_measured_frame = o.frame;
    o.status = "ok";
  } catch (const InputError& e) {
    // A frame without a pile (empty rig, material out of view) is part of a recording.
    o.status = e.detail();
  }
}

std::string num(double v, const char* fmt = "%.4f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string csvQuote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

VideoAnalysis analyseVideo(FrameSource& source, const CameraModel& camera,
                           const cv::Mat& background, const VideoOptions& options) {
  GT_ASSERT(options.every >= 1);
  VideoAnalysis out;
  out.fps = camera.fps > 0 ? camera.fps : source.containerFps();
  if (!(out.fps > 0))
    GT_INPUT_ERROR(atKey("camera.fps"),
                   "frame rate unknown: give camera.fps in the manifest or "
                   "--fps (an image sequence carries none)");
  const bool needs_scale = options.mode != VideoMode::onset;
  if (needs_scale) requireScale(camera);
  std::optional<Undistorter> undistort;
  if (camera.intrinsics && !camera.intrinsics->distortion.empty())
    undistort.emplace(*camera.intrinsics);
  const cv::Mat bg = background.empty() || !undistort ? background : undistort->apply(background);
  MotionOnsetDetector onset(options.onset, camera.roi.value_or(cv::Rect()));
  while (auto frame = source.next()) {
    const int index = source.framesRead() - 1;
    if (options.max_frames > 0 && index >= options.max_frames) break;
    if (camera.resolution)
      requireImageSize(*frame, *camera.resolution,
                       source.source() + " frame " + std::to_string(index));
    cv::Mat f = undistort ? undistort->apply(*frame) : *frame;
    onset.add(f);
    FrameObservation o;
    o.frame = index;
    o.time = index / out.fps;
    o.status = "skipped";
    if (needs_scale && index % options.every == 0) measureFrame(o, f, bg, camera, options, out);
    out.frames.push_back(std::move(o));
  }
  if (out.frames.empty()) GT_INPUT_ERROR(atFile(source.source()), "the recording holds no frame");
  const auto& changed = onset.changedFraction();
  for (size_t i = 0; i < out.frames.size() && i < changed.size(); ++i)
    out.frames[i].changed_fraction = changed[i];
  out.noise_sigma = onset.noiseSigma();
  out.onset_frame = onset.onsetFrame();
  out.onset_time = out.onset_frame >= 0 ? out.onset_frame / out.fps : -1;
  return out;
}

std::string videoTimeSeriesCsv(const VideoAnalysis& a, VideoMode mode) {
  std::ostringstream s;
  s << "frame,t_s,t_from_event_s,changed_fraction,status";
  if (mode == VideoMode::pile)
    s << ",pile_height_mm,base_diameter_mm,angle_left_deg,angle_right_deg,angle_of_repose_deg,"
         "angle_fit_stderr_deg";
  if (mode == VideoMode::hopper)
    s << ",mean_surface_height_mm,drained_angle_deg,drained_angle_stderr_deg";
  s << "\n";
  for (const FrameObservation& o : a.frames) {
    s << o.frame << "," << num(o.time, "%.6f") << ","
      << (a.onset_frame >= 0 ? num(o.time - a.onset_time, "%.6f") : "") << ","
      << num(o.changed_fraction, "%.6g") << "," << csvQuote(o.status);
    auto angle = [](const FlankFit& f) {
      return f.valid ? num(f.angle / units::deg) : std::string();
    };
    if (mode == VideoMode::pile) {
      if (o.measured) {
        const bool both = o.pile.left.valid && o.pile.right.valid;
        s << "," << num(o.pile.pile_height / units::mm) << ","
          << num(o.pile.base_diameter / units::mm) << "," << angle(o.pile.left) << ","
          << angle(o.pile.right) << "," << (both ? num(o.pile.angle_of_repose / units::deg) : "")
          << "," << (both ? num(o.pile.angle_fit_stderr / units::deg) : "");
      } else {
        s << ",,,,,,";
      }
    }
    if (mode == VideoMode::hopper) {
      const bool both = o.measured && o.drained.left.valid && o.drained.right.valid;
      s << "," << (o.measured ? num(o.surface_mean_height / units::mm) : "") << ","
        << (both ? num(o.drained.angle / units::deg) : "") << ","
        << (both ? num(o.drained.angle_stderr / units::deg) : "");
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace graintwin::vision
