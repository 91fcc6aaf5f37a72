#include "graintwin/vision/recording_writer.h"

#include <cstdio>
#include <filesystem>
#include <regex>
#include <vector>

#include "graintwin/core/error.h"
#include "graintwin/vision/image_io.h"
#include "input_location.h"

namespace graintwin::vision {

RecordingWriter::RecordingWriter(std::string path_or_pattern, double fps, cv::Size frame_size,
                                 int first_index)
    : target_(std::move(path_or_pattern)), first_(first_index), size_(frame_size) {
  GT_ASSERT(fps > 0 && frame_size.area() > 0);
  static const std::regex conversion("%0?[0-9]*d");
  sequence_ = std::regex_search(target_, conversion);
  if (sequence_) return;
  const std::string ext = std::filesystem::path(target_).extension().string();
  int fourcc = 0;
  if (ext == ".avi")
    fourcc = imageio::fourcc('M', 'J', 'P', 'G');
  else if (ext == ".mp4")
    fourcc = imageio::fourcc('m', 'p', '4', 'v');
  else
    GT_INPUT_ERROR(atFile(target_),
                   "expected a numbered image pattern (frame_%04d.png) or a "
                   ".avi / .mp4 video file");
  video_ = imageio::openVideoWriter(target_, fourcc, fps, frame_size);
  if (!video_) GT_INPUT_ERROR(atFile(target_), "cannot open the video for writing");
}

void RecordingWriter::write(const cv::Mat& frame) {
  if (frame.size() != size_ || frame.type() != CV_8UC3)
    throw Error("recording frame " + std::to_string(written_) + " is not an 8-bit BGR " +
                    std::to_string(size_.width) + "x" + std::to_string(size_.height) + " image",
                GT_CODE_LOCATION);
  if (sequence_) {
    std::vector<char> name(target_.size() + 32);
    std::snprintf(name.data(), name.size(), target_.c_str(), first_ + written_);
    writeImageAtomically(name.data(), frame);
  } else {
    video_->write(frame);
  }
  ++written_;
}

}  // namespace graintwin::vision
