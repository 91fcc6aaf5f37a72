// Writes a synthetic (or any) recording frame by frame: a numbered image sequence
// ("out/frame_%04d.png", each frame written atomically) or a video file (.avi: Motion-JPEG,
// .mp4: mp4v, through VideoWriter). The simulator renders its frames with renderer.h and writes
// them here; FrameSource reads them back.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "graintwin/imageio/video_files.h"

namespace graintwin::vision {

class RecordingWriter {
 public:
  // `fps` (1/s, > 0) is stored in video containers; `first_index` numbers a sequence's first frame.
  // Throws InputError when the video cannot be opened for writing or the pattern has no %d.
  RecordingWriter(std::string path_or_pattern, double fps, cv::Size frame_size,
                  int first_index = 0);
  // Appends one 8-bit BGR frame of the recording's size (Error otherwise).
  void write(const cv::Mat& frame);
  int framesWritten() const { return written_; }
  bool isSequence() const { return sequence_; }

 private:
  std::string target_;                           // pattern or video path
  bool sequence_ = false;                        // numbered images rather than one video file
  int first_ = 0;                                // -, index of the first frame of a sequence
  int written_ = 0;                              // -, frames written so far
  cv::Size size_;                                // px, frame size
  std::unique_ptr<imageio::VideoWriter> video_;  // the open video file (video only)
};

}  // namespace graintwin::vision
