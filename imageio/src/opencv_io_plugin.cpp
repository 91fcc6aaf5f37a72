// libgraintwin_opencv_io.so: OpenCV's imgcodecs and videoio behind the entry points of
// opencv_io_abi.h, loaded by the program when it first needs them.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "opencv_io_abi.h"

namespace {

class CaptureReader final : public graintwin::imageio::VideoReader {
 public:
  explicit CaptureReader(cv::VideoCapture c) : capture_(std::move(c)) {}
  bool read(cv::Mat& frame) override { return capture_.read(frame) && !frame.empty(); }
  double fps() const override { return capture_.get(cv::CAP_PROP_FPS); }

 private:
  mutable cv::VideoCapture capture_;
};

class FileWriter final : public graintwin::imageio::VideoWriter {
 public:
  explicit FileWriter(cv::VideoWriter w) : writer_(std::move(w)) {}
  void write(const cv::Mat& frame) override { writer_.write(frame); }

 private:
  cv::VideoWriter writer_;
};

}  // namespace

extern "C" {

__attribute__((visibility("default"))) bool graintwin_imdecode(
    const std::vector<unsigned char>* bytes, int flags, cv::Mat* out, std::string* error) {
  try {
    *out = cv::imdecode(*bytes, flags);
    return true;
  } catch (const cv::Exception& e) {
    *error = e.what();
    return false;
  }
}

__attribute__((visibility("default"))) bool graintwin_imencode(const std::string* ext,
                                                               const cv::Mat* image,
                                                               const std::vector<int>* params,
                                                               std::vector<unsigned char>* out,
                                                               std::string* error) {
  try {
    if (cv::imencode(*ext, *image, *out, *params)) return true;
    *error = "OpenCV cannot encode it";
  } catch (const cv::Exception& e) {
    *error = e.what();
  }
  return false;
}

__attribute__((visibility("default"))) graintwin::imageio::VideoReader* graintwin_open_video_reader(
    const std::string* path) {
  try {
    cv::VideoCapture c;
    c.open(*path, cv::CAP_FFMPEG);
    if (!c.isOpened()) c.open(*path, cv::CAP_ANY);
    return c.isOpened() ? new CaptureReader(std::move(c)) : nullptr;
  } catch (const cv::Exception&) {
    return nullptr;
  }
}

__attribute__((visibility("default"))) graintwin::imageio::VideoWriter* graintwin_open_video_writer(
    const std::string* path, int fourcc, double fps, int width, int height) {
  try {
    cv::VideoWriter w(*path, fourcc, fps, cv::Size(width, height), true);
    return w.isOpened() ? new FileWriter(std::move(w)) : nullptr;
  } catch (const cv::Exception&) {
    return nullptr;
  }
}

}  // extern "C"
