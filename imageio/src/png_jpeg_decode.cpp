#include "png_jpeg_decode.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string_view>

#include <jpeglib.h>
#include <png.h>

#include <opencv2/imgproc.hpp>

namespace graintwin::imageio {
namespace {

std::uint32_t bigEndian32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         p[3];
}

// An 8-bit PNG without chunks that would make libpng's simplified reader change the values
// (gAMA, iCCP, cHRM, sRGB: colour management) or OpenCV turn the image (eXIf).
bool plainPng(const std::vector<unsigned char>& b) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (b.size() < 33 || std::memcmp(b.data(), sig, 8) != 0) return false;
  if (b[24] != 8) return false;  // IHDR bit depth
  size_t at = 8;
  while (at + 8 <= b.size()) {
    const std::uint32_t length = bigEndian32(&b[at]);
    const std::string_view type(reinterpret_cast<const char*>(&b[at + 4]), 4);
    if (type == "IDAT" || type == "IEND") return true;
    if (type == "gAMA" || type == "iCCP" || type == "cHRM" || type == "sRGB" || type == "eXIf")
      return false;
    at += 12 + size_t(length);
  }
  return false;
}

std::optional<cv::Mat> decodePng(const std::vector<unsigned char>& b) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, b.data(), b.size())) return std::nullopt;
  const bool alpha = img.format & PNG_FORMAT_FLAG_ALPHA;
  img.format = alpha ? PNG_FORMAT_BGRA : PNG_FORMAT_BGR;
  cv::Mat out(static_cast<int>(img.height), static_cast<int>(img.width), alpha ? CV_8UC4 : CV_8UC3);
  if (!png_image_finish_read(&img, nullptr, out.data, static_cast<png_int_32>(out.step), nullptr)) {
    png_image_free(&img);
    return std::nullopt;
  }
  if (alpha) cv::cvtColor(out, out, cv::COLOR_BGRA2BGR);  // OpenCV drops alpha, as stored
  return out;
}

// A baseline or progressive JPEG of 1 or 3 components without an EXIF segment (OpenCV would
// apply its orientation).
bool plainJpeg(const std::vector<unsigned char>& b) {
  if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return false;
  size_t at = 2;
  while (at + 4 <= b.size() && b[at] == 0xFF) {
    const unsigned char marker = b[at + 1];
    if (marker == 0xDA) return true;  // start of scan: no EXIF before it
    const size_t length = (size_t(b[at + 2]) << 8) | b[at + 3];
    if (marker == 0xE1 && at + 10 <= b.size() && std::memcmp(&b[at + 4], "Exif", 4) == 0)
      return false;
    at += 2 + length;
  }
  return false;
}

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
};

void onJpegError(j_common_ptr c) {
  std::longjmp(reinterpret_cast<JpegError*>(c->err)->jump, 1);
}

void quiet(j_common_ptr, int) {}

std::optional<cv::Mat> decodeJpeg(const std::vector<unsigned char>& b) {
  jpeg_decompress_struct info;
  JpegError err;
  info.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = onJpegError;
  err.mgr.emit_message = quiet;
  cv::Mat out;
  if (setjmp(err.jump)) {
    jpeg_destroy_decompress(&info);
    return std::nullopt;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, b.data(), static_cast<unsigned long>(b.size()));
  jpeg_read_header(&info, TRUE);
  if (info.num_components != 1 && info.num_components != 3) {
    jpeg_destroy_decompress(&info);
    return std::nullopt;
  }
  // As OpenCV's JPEG reader: BGR straight from libjpeg-turbo, grey replicated after.
  const bool grey = info.num_components == 1;
  info.out_color_space = grey ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_start_decompress(&info);
  out.create(static_cast<int>(info.output_height), static_cast<int>(info.output_width),
             grey ? CV_8UC1 : CV_8UC3);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = out.ptr<unsigned char>(static_cast<int>(info.output_scanline));
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  if (grey) cv::cvtColor(out, out, cv::COLOR_GRAY2BGR);
  return out;
}

}  // namespace

std::optional<cv::Mat> decodePngOrJpeg(const std::vector<unsigned char>& bytes) {
  if (plainPng(bytes)) return decodePng(bytes);
  if (plainJpeg(bytes)) return decodeJpeg(bytes);
  return std::nullopt;
}

}  // namespace graintwin::imageio
