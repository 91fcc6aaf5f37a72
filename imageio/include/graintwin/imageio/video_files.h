// Video files read and written by OpenCV's videoio through the plugin (imageio/CMakeLists.txt),
// loaded when the first video is opened.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace graintwin::imageio {

class VideoReader {
 public:
  virtual ~VideoReader() = default;
  // The next frame (8-bit BGR); false at the end.
  virtual bool read(cv::Mat& frame) = 0;
  // Frame rate stored in the container (1/s; 0 when unknown).
  virtual double fps() const = 0;
};

class VideoWriter {
 public:
  virtual ~VideoWriter() = default;
  virtual void write(const cv::Mat& frame) = 0;
};

// nullptr when the file cannot be opened (FFmpeg backend first, as cv::VideoCapture).
std::unique_ptr<VideoReader> openVideoReader(const std::string& path);
// nullptr when the file cannot be opened for writing. `fourcc` as cv::VideoWriter::fourcc.
std::unique_ptr<VideoWriter> openVideoWriter(const std::string& path, int fourcc, double fps,
                                             cv::Size frame_size);
int fourcc(char c1, char c2, char c3, char c4);

}  // namespace graintwin::imageio
