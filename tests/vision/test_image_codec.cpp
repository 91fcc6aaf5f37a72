// graintwin::imageio decodes 8-bit PNG and JPEG itself (libpng, libjpeg) to the very pixels
// OpenCV's imdecode gives, so a vision command need not load imgcodecs; the rest goes through
// the OpenCV plugin, loaded on first use.
#include <catch2/catch.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "graintwin/imageio/image_codec.h"
#include "scenes.h"

using namespace graintwin;

namespace {

cv::Mat photo() {
  const auto pile = scenes::conePile(0.6, 0.6, 0.03, 1e-3, 5);
  graintwin::vision::CameraEffects fx;
  fx.noise_sigma = 4.0 / 255;
  return scenes::render(pile, scenes::slumpWalls(),
                        scenes::sideCamera(320, 200, 4000, 1, 0.01, 170), fx, 1);
}

void requireSame(const cv::Mat& a, const cv::Mat& b) {
  REQUIRE(a.size() == b.size());
  REQUIRE(a.type() == b.type());
  CHECK(cv::norm(a, b, cv::NORM_INF) == 0);
}

std::vector<unsigned char> encoded(const std::string& ext, const cv::Mat& m,
                                   std::vector<int> params = {}) {
  std::vector<unsigned char> out;
  REQUIRE(cv::imencode(ext, m, out, params));
  return out;
}

}  // namespace

TEST_CASE("imageio: PNG and JPEG decode to OpenCV's pixels", "[vision][imageio]") {
  const cv::Mat colour = photo();
  cv::Mat grey, bgra;
  cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(colour, bgra, cv::COLOR_BGR2BGRA);
  bgra.forEach<cv::Vec4b>([](cv::Vec4b& p, const int* at) { p[3] = static_cast<uchar>(at[1]); });
  for (const cv::Mat* m : std::initializer_list<const cv::Mat*>{&colour, &grey, &bgra}) {
    for (const char* ext : {".png", ".jpg"}) {
      if (m == &bgra && std::string(ext) == ".jpg") continue;
      const std::vector<unsigned char> bytes = encoded(ext, *m);
      requireSame(imageio::decodeImage(bytes, imageio::Decode::colour),
                  cv::imdecode(bytes, cv::IMREAD_COLOR));
    }
  }
  // A progressive JPEG and a 16-bit PNG (the latter through the plugin).
  requireSame(
      imageio::decodeImage(encoded(".jpg", colour, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}),
                           imageio::Decode::colour),
      cv::imdecode(encoded(".jpg", colour, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}), cv::IMREAD_COLOR));
  cv::Mat deep;
  colour.convertTo(deep, CV_16UC3, 257);
  const std::vector<unsigned char> png16 = encoded(".png", deep);
  requireSame(imageio::decodeImage(png16, imageio::Decode::colour),
              cv::imdecode(png16, cv::IMREAD_COLOR));
  requireSame(imageio::decodeImage(png16, imageio::Decode::unchanged),
              cv::imdecode(png16, cv::IMREAD_UNCHANGED));
  CHECK(imageio::openCvIoLoaded());
  // Not an image: empty.
  CHECK(imageio::decodeImage({'n', 'o', 'p', 'e'}, imageio::Decode::colour).empty());
}
