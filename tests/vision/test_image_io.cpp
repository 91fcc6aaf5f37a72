// Bad image files get clear InputErrors; good ones load.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "graintwin/core/error.h"
#include "graintwin/vision/image_io.h"

using namespace graintwin;
using namespace graintwin::vision;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  const fs::path d =
      fs::temp_directory_path() / ("graintwin_vision_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

cv::Mat testImage() {
  cv::Mat img(120, 160, CV_8UC3, cv::Scalar(200, 210, 220));
  cv::circle(img, {80, 60}, 30, {20, 30, 40}, -1);
  return img;
}

void writeBytes(const fs::path& p, const std::vector<unsigned char>& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

TEST_CASE("a written image reads back identically (PNG, atomically)", "[vision][io]") {
  const fs::path p = tempDir() / "ok.png";
  writeImageAtomically(p.string(), testImage());
  const cv::Mat back = loadImage(p.string());
  REQUIRE(back.size() == cv::Size(160, 120));
  CHECK(cv::norm(back, testImage(), cv::NORM_INF) == 0);
  // No temporary file is left beside the target.
  int files = 0;
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    if (e.path().filename().string().find("ok.png") != std::string::npos) ++files;
  CHECK(files == 1);
}

TEST_CASE("missing, empty, truncated and non-image files are InputErrors", "[vision][io]") {
  const fs::path d = tempDir();
  REQUIRE_THROWS_WITH(loadImage((d / "nope.png").string()), Catch::Contains("does not exist"));
  writeBytes(d / "empty.png", {});
  REQUIRE_THROWS_AS(loadImage((d / "empty.png").string()), InputError);
  REQUIRE_THROWS_WITH(loadImage((d / "empty.png").string()), Catch::Contains("empty"));

  std::vector<unsigned char> png, jpg;
  cv::imencode(".png", testImage(), png);
  cv::imencode(".jpg", testImage(), jpg);
  writeBytes(d / "cut.png", std::vector<unsigned char>(png.begin(), png.begin() + png.size() / 2));
  REQUIRE_THROWS_WITH(loadImage((d / "cut.png").string()), Catch::Contains("truncated PNG"));
  writeBytes(d / "cut.jpg",
             std::vector<unsigned char>(jpg.begin(), jpg.begin() + jpg.size() * 2 / 3));
  REQUIRE_THROWS_WITH(loadImage((d / "cut.jpg").string()), Catch::Contains("truncated JPEG"));
  writeBytes(d / "full.jpg", jpg);
  CHECK(loadImage((d / "full.jpg").string()).size() == cv::Size(160, 120));

  writeBytes(d / "text.png", {'h', 'e', 'l', 'l', 'o', '\n'});
  REQUIRE_THROWS_WITH(loadImage((d / "text.png").string()),
                      Catch::Contains("not a readable image"));
  REQUIRE_THROWS_WITH(loadImage(d.string()), Catch::Contains("directory"));
  // The error names the file.
  try {
    loadImage((d / "cut.png").string());
  } catch (const InputError& e) {
    CHECK(e.location().file == (d / "cut.png").string());
  }
}

TEST_CASE("an image of the wrong size against the manifest is refused", "[vision][io]") {
  REQUIRE_NOTHROW(requireImageSize(testImage(), {160, 120}, "a.png"));
  REQUIRE_THROWS_WITH(requireImageSize(testImage(), {1920, 1080}, "a.png"),
                      Catch::Contains("160x120") && Catch::Contains("1920x1080"));
}
