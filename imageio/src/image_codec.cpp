#include "graintwin/imageio/image_codec.h"

#include "graintwin/core/error.h"
#include "opencv_io_loader.h"
#include "png_jpeg_decode.h"

namespace graintwin::imageio {
namespace {

// OpenCV's flag values (opencv2/imgcodecs.hpp), which the plugin passes on.
constexpr int kImreadUnchanged = -1, kImreadColor = 1, kImwritePngCompression = 16;

}  // namespace

cv::Mat decodeImage(const std::vector<unsigned char>& bytes, Decode mode) {
  if (mode == Decode::colour)
    if (std::optional<cv::Mat> fast = decodePngOrJpeg(bytes)) return *fast;
  cv::Mat out;
  std::string error;
  if (!openCvIo().imdecode(&bytes, mode == Decode::colour ? kImreadColor : kImreadUnchanged, &out,
                           &error))
    GT_INPUT_ERROR(InputLocation{}, "cannot decode the image: " + error);
  return out;
}

std::vector<unsigned char> encodeImage(const std::string& ext, const cv::Mat& image) {
  std::vector<int> params;
  if (ext == ".png" || ext == ".PNG") params = {kImwritePngCompression, 6};
  std::vector<unsigned char> out;
  std::string error;
  if (!openCvIo().imencode(&ext, &image, &params, &out, &error))
    throw Error("cannot encode the image as " + ext + ": " + error, GT_CODE_LOCATION);
  return out;
}

bool openCvIoLoaded() {
  return openCvIoWasLoaded();
}

}  // namespace graintwin::imageio
