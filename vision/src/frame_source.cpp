#include "graintwin/vision/frame_source.h"

#include <cstdio>
#include <filesystem>
#include <regex>

#include "graintwin/core/error.h"
#include "graintwin/vision/image_io.h"
#include "input_location.h"

namespace graintwin::vision {
namespace {

bool isPattern(const std::string& s) {
  static const std::regex conversion("%0?[0-9]*d");
  return std::regex_search(s, conversion);
}

}  // namespace

FrameSource::FrameSource(std::string path_or_pattern, std::optional<int> first_index)
    : source_(std::move(path_or_pattern)) {
  if (isPattern(source_)) {
    sequence_ = true;
    if (first_index) {
      first_ = *first_index;
      if (!std::filesystem::exists(framePath(first_)))
        GT_INPUT_ERROR(atFile(framePath(first_)), "first frame of the sequence does not exist");
      return;
    }
    for (first_ = 0; first_ < 10; ++first_)
      if (std::filesystem::exists(framePath(first_))) return;
    GT_INPUT_ERROR(atFile(source_), "no frame of the image sequence found (tried indices 0 to 9)");
  }
  if (!std::filesystem::exists(source_))
    GT_INPUT_ERROR(atFile(source_), "video file does not exist");
  capture_.open(source_, cv::CAP_FFMPEG);
  if (!capture_.isOpened()) capture_.open(source_, cv::CAP_ANY);
  if (!capture_.isOpened())
    GT_INPUT_ERROR(atFile(source_), "cannot open the video (unknown container or codec)");
  container_fps_ = capture_.get(cv::CAP_PROP_FPS);
  if (!(container_fps_ > 0 && container_fps_ < 1e7)) container_fps_ = 0;
}

std::string FrameSource::framePath(int index) const {
  std::vector<char> buf(source_.size() + 32);
  std::snprintf(buf.data(), buf.size(), source_.c_str(), index);
  return buf.data();
}

std::optional<cv::Mat> FrameSource::next() {
  if (sequence_) {
    const std::string path = framePath(first_ + read_);
    if (!std::filesystem::exists(path)) return std::nullopt;
    cv::Mat frame = loadImage(path);
    ++read_;
    return frame;
  }
  cv::Mat frame;
  if (!capture_.read(frame) || frame.empty()) {
    if (read_ == 0) GT_INPUT_ERROR(atFile(source_), "the video holds no readable frame");
    return std::nullopt;
  }
  ++read_;
  return frame;
}

}  // namespace graintwin::vision
