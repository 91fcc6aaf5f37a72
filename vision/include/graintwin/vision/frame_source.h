// Frames from a video file (VideoCapture, ffmpeg backend) or a numbered image sequence
// ("frames/img_%04d.png", printf style), read one at a time.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "graintwin/imageio/video_files.h"

namespace graintwin::vision {

class FrameSource {
 public:
  // A pattern containing a printf integer conversion (%d, %04d) is a sequence starting at the
  // first existing index in 0..9 (or `first_index` when given) and running to the highest
  // number in its folder; anything else is a video file. Throws InputError when nothing can be
  // opened, and for a gap in the sequence's numbering (naming the missing frames' files, as
  // ingest does: core/frame_numbering.h).
  explicit FrameSource(std::string path_or_pattern, std::optional<int> first_index = {});

  // The next frame (8-bit BGR) or an empty optional at the end. A frame that cannot be read
  // (or has vanished since the numbering was checked) is an InputError.
  std::optional<cv::Mat> next();
  int framesRead() const { return read_; }
  bool isSequence() const { return sequence_; }
  // Frame rate stored in the video container (0 for sequences or when unknown).
  double containerFps() const { return container_fps_; }
  const std::string& source() const { return source_; }
  // Path of sequence frame `index` (for error messages and tests).
  std::string framePath(int index) const;

 private:
  // A gap between first_ and the highest frame number present is an InputError; else sets
  // count_.
  void checkNumbering();
  std::string source_;
  bool sequence_ = false;
  int first_ = 0;
  int count_ = 0;  // frames of a sequence
  int read_ = 0;
  double container_fps_ = 0;
  std::unique_ptr<imageio::VideoReader> capture_;  // video files (OpenCV plugin)
};

}  // namespace graintwin::vision
