#include "graintwin/imageio/video_files.h"

#include "opencv_io_loader.h"

namespace graintwin::imageio {

std::unique_ptr<VideoReader> openVideoReader(const std::string& path) {
  return std::unique_ptr<VideoReader>(openCvIo().open_reader(&path));
}

std::unique_ptr<VideoWriter> openVideoWriter(const std::string& path, int fourcc, double fps,
                                             cv::Size frame_size) {
  return std::unique_ptr<VideoWriter>(
      openCvIo().open_writer(&path, fourcc, fps, frame_size.width, frame_size.height));
}

int fourcc(char c1, char c2, char c3, char c4) {
  return (c1 & 255) + ((c2 & 255) << 8) + ((c3 & 255) << 16) + ((c4 & 255) << 24);
}

}  // namespace graintwin::imageio
