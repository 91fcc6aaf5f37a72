#include "graintwin/vision/frame_source.h"

#include <algorithm>
#include <filesystem>
#include <regex>

#include "graintwin/core/error.h"
#include "graintwin/core/frame_numbering.h"
#include "graintwin/vision/image_io.h"
#include "input_location.h"

namespace graintwin::vision {
namespace {

namespace fs = std::filesystem;

bool isPattern(const std::string& s) {
  static const std::regex conversion("%0?[0-9]*d");
  return std::regex_search(s, conversion);
}

// The frame numbers of the files in the pattern's folder, increasing.
std::vector<long long> sequenceNumbers(const std::string& pattern) {
  const fs::path path(pattern);
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (std::regex_replace(dir.string(), std::regex("%%"), "").find('%') != std::string::npos)
    GT_INPUT_ERROR(atFile(pattern),
                   "the frame number (%d) must be in the file name, not in a folder name");
  const std::string name = path.filename().string();
  std::vector<long long> found;
  std::error_code error;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    const auto number = frameNumberOf(name, it->path().filename().string());
    std::error_code type_error;
    if (number && it->is_regular_file(type_error)) found.push_back(*number);
  }
  if (error)
    GT_INPUT_ERROR(atFile(pattern),
                   "cannot list the frames' folder " + dir.string() + ": " + error.message());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

FrameSource::FrameSource(std::string path_or_pattern, std::optional<int> first_index)
    : source_(std::move(path_or_pattern)) {
  if (isPattern(source_)) {
    sequence_ = true;
    if (!isFramePattern(source_))
      GT_INPUT_ERROR(atFile(source_),
                     "expected exactly one %d or %0Nd conversion and no other '%' in an image "
                     "sequence (e.g. frames/frame_%05d.png)");
    if (first_index) {
      first_ = *first_index;
      if (!fs::exists(framePath(first_)))
        GT_INPUT_ERROR(atFile(framePath(first_)), "first frame of the sequence does not exist");
    } else {
      first_ = 0;
      while (first_ < 10 && !fs::exists(framePath(first_))) ++first_;
      if (first_ == 10)
        GT_INPUT_ERROR(atFile(source_),
                       "no frame of the image sequence found (tried indices 0 to 9)");
    }
    checkNumbering();
    return;
  }
  if (!fs::exists(source_)) GT_INPUT_ERROR(atFile(source_), "video file does not exist");
  capture_ = imageio::openVideoReader(source_);
  if (!capture_)
    GT_INPUT_ERROR(atFile(source_), "cannot open the video (unknown container or codec)");
  container_fps_ = capture_->fps();
  if (!(container_fps_ > 0 && container_fps_ < 1e7)) container_fps_ = 0;
}

void FrameSource::checkNumbering() {
  std::vector<long long> numbers = sequenceNumbers(source_);
  numbers.erase(numbers.begin(), std::lower_bound(numbers.begin(), numbers.end(), first_));
  const long long last = numbers.empty() ? first_ : numbers.back();
  const FrameRuns gaps = frameGaps(first_, last, numbers);
  if (!gaps.empty())
    GT_INPUT_ERROR(atFile(source_), missingFramesText(source_, gaps) + " (the sequence runs from " +
                                        framePath(first_) + " to " +
                                        framePath(static_cast<int>(last)) +
                                        "); a sequence is read whole, without gaps");
  count_ = static_cast<int>(last - first_ + 1);
}

std::string FrameSource::framePath(int index) const {
  return graintwin::framePath(source_, index);
}

std::optional<cv::Mat> FrameSource::next() {
  if (sequence_) {
    if (read_ >= count_) return std::nullopt;
    cv::Mat frame = loadImage(framePath(first_ + read_));
    ++read_;
    return frame;
  }
  cv::Mat frame;
  if (!capture_->read(frame)) {
    if (read_ == 0) GT_INPUT_ERROR(atFile(source_), "the video holds no readable frame");
    return std::nullopt;
  }
  ++read_;
  return frame;
}

}  // namespace graintwin::vision
