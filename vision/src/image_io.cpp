#include "graintwin/vision/image_io.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "graintwin/imageio/image_codec.h"

#include "graintwin/core/atomic_file.h"
#include "graintwin/core/error.h"
#include "input_location.h"

namespace graintwin::vision {
namespace {

std::vector<unsigned char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) GT_INPUT_ERROR(atFile(path), "cannot open the image file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool startsWith(const std::vector<unsigned char>& b, std::initializer_list<unsigned char> sig) {
  if (b.size() < sig.size()) return false;
  size_t i = 0;
  for (unsigned char c : sig)
    if (b[i++] != c) return false;
  return true;
}

// A PNG ends with an IEND chunk, a JPEG with FF D9: decoders often return a partial image for a
// truncated file, so the ends are checked before decoding.
void requireComplete(const std::vector<unsigned char>& b, const std::string& path) {
  if (startsWith(b, {0x89, 'P', 'N', 'G'})) {
    const unsigned char iend[] = {'I', 'E', 'N', 'D'};
    const bool ok = b.size() >= 12 && std::equal(iend, iend + 4, b.end() - 8);
    if (!ok) GT_INPUT_ERROR(atFile(path), "truncated PNG: no IEND chunk at the end");
  } else if (startsWith(b, {0xFF, 0xD8})) {
    size_t end = b.size();
    while (end > 2 && b[end - 1] == 0) --end;  // tolerate zero padding after EOI
    const bool ok = end >= 4 && b[end - 2] == 0xFF && b[end - 1] == 0xD9;
    if (!ok) GT_INPUT_ERROR(atFile(path), "truncated JPEG: no end-of-image marker");
  }
}

}  // namespace

cv::Mat loadImage(const std::string& path) {
  if (!std::filesystem::exists(path)) GT_INPUT_ERROR(atFile(path), "image file does not exist");
  if (std::filesystem::is_directory(path))
    GT_INPUT_ERROR(atFile(path), "expected an image file, found a directory");
  const std::vector<unsigned char> bytes = readBytes(path);
  if (bytes.empty()) GT_INPUT_ERROR(atFile(path), "image file is empty (0 bytes)");
  requireComplete(bytes, path);
  cv::Mat image;
  try {
    image = imageio::decodeImage(bytes, imageio::Decode::colour);
  } catch (const InputError& e) {
    GT_INPUT_ERROR(atFile(path), e.detail());
  }
  if (image.empty())
    GT_INPUT_ERROR(atFile(path), "not a readable image (unknown format or corrupt data)");
  if (image.depth() != CV_8U) image.convertTo(image, CV_8U, 1.0 / 256);
  return image;
}

void writeImageAtomically(const std::string& path, const cv::Mat& image) {
  GT_ASSERT(!image.empty());
  std::string ext = std::filesystem::path(path).extension().string();
  if (ext.empty()) ext = ".png";
  const std::vector<unsigned char> buffer = imageio::encodeImage(ext, image);
  writeFileAtomically(path, std::string(buffer.begin(), buffer.end()));
}

void requireImageSize(const cv::Mat& image, cv::Size expected, const std::string& what) {
  if (image.size() == expected) return;
  GT_INPUT_ERROR(atFile(what),
                 "image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                     " px but the manifest's camera.resolution says " +
                     std::to_string(expected.width) + "x" + std::to_string(expected.height));
}

}  // namespace graintwin::vision
