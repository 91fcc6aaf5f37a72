// Recordings: image sequences and video files, the release frame from motion onset (issue:
// within 1 frame on rendered sequences) and per-frame observables as a time series.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include <opencv2/videoio.hpp>

#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/frame_source.h"
#include "graintwin/vision/image_io.h"
#include "graintwin/vision/recording_writer.h"
#include "graintwin/vision/video_analysis.h"
#include "scenes.h"

using namespace graintwin;
using namespace graintwin::vision;
namespace fs = std::filesystem;

namespace {

constexpr double kFps = 500;
constexpr double kPxPerM = 1500;
constexpr double kColumnRadius = 0.030, kColumnHeight = 0.090, kParticle = 2e-3;

// Level with the column's top, so the top is seen edge-on: from below, perspective would show
// the front rim 1.5 mm higher than the rim in the axis plane.
RenderCamera camera() {
  return scenes::sideCamera(240, 200, kPxPerM, 1.0, 0.092, 185);
}

// The column of a slump test, a shell of spheres; `tau` s after release it falls and spreads.
scenes::Spheres column(double tau) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> j(-1, 1);
  scenes::Spheres s;
  const double d = 1.5 * kParticle;
  const double drop = 0.5 * 9.81 * tau * tau, spread = 1 + 8 * tau;
  for (double z = kParticle; z < kColumnHeight; z += d) {
    const int n = static_cast<int>(2 * std::numbers::pi * kColumnRadius / d);
    for (int k = 0; k < n; ++k) {
      const double phi = (k + 0.5 * j(rng)) * 2 * std::numbers::pi / n;
      const double r = kParticle * (1 + 0.15 * j(rng));
      const double rho = (kColumnRadius - r) * spread;
      s.add({rho * std::cos(phi), rho * std::sin(phi), std::max(r, z - drop * z / kColumnHeight)},
            r, {0.15f, 0.15f, 0.15f});
    }
  }
  for (double x = -kColumnRadius; x < kColumnRadius; x += d)  // the top
    for (double y = -kColumnRadius; y < kColumnRadius; y += d)
      if (std::hypot(x, y) < kColumnRadius - kParticle)
        s.add({x * spread, y * spread, kColumnHeight - drop}, kParticle, {0.15f, 0.15f, 0.15f});
  return s;
}

// The tube halves, moved apart by `opening` m.
Walls rig(double opening) {
  Walls w = scenes::slumpWalls();
  for (int side : {-1, 1}) {
    WallCylinder half;
    half.base = {side * opening, 0, 0};
    half.ref = {double(side), 0, 0};
    half.radius = kColumnRadius + 0.002;
    half.length = 0.12;
    half.arc_from = -0.5 * std::numbers::pi;
    half.arc_to = 0.5 * std::numbers::pi;
    half.colour = {0.7f, 0.8f, 0.85f};
    half.opacity = 0.3;
    w.cylinders.push_back(half);
  }
  return w;
}

// Frame i of a recording released at t_release: halves swing out at 2 m/s.
cv::Mat frame(int i, double t_release) {
  const double t = i / kFps, tau = std::max(0.0, t - t_release);
  CameraEffects fx;
  fx.noise_sigma = 4.0 / 255;
  fx.noise_seed = 1000 + i;
  return scenes::render(column(tau), rig(2.0 * tau), camera(), fx, 1);
}

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("graintwin_vision_video_" + std::to_string(::getpid())) / name;
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("release frame within 1 frame on rendered image sequences", "[vision][video]") {
  for (int release : {5, 9}) {
    // Released 0.4 frame intervals before frame `release`: that is the first frame with motion.
    const double t_release = (release - 0.4) / kFps;
    const fs::path dir = tempDir("seq" + std::to_string(release));
    const int frames = release + 5;
    for (int i = 0; i < frames; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "img_%04d.png", i + 1);  // numbering from 1
      writeImageAtomically((dir / name).string(), frame(i, t_release));
    }
    FrameSource src((dir / "img_%04d.png").string());
    CameraModel cam;
    cam.fps = kFps;
    VideoOptions o;
    o.mode = VideoMode::onset;
    const VideoAnalysis a = analyseVideo(src, cam, {}, o);
    std::printf("sequence: onset frame %d (true %d), t = %.4f s, noise %.2f grey levels\n",
                a.onset_frame, release, a.onset_time, a.noise_sigma);
    REQUIRE(a.frames.size() == size_t(frames));
    CHECK(std::abs(a.onset_frame - release) <= 1);
    CHECK(a.onset_time == Approx(a.onset_frame / kFps));
  }
}

TEST_CASE("release frame within 1 frame in a video file; per-frame pile time series",
          "[vision][video]") {
  const int release = 7, frames = 12;
  const double t_release = (release - 0.4) / kFps;
  const fs::path path = tempDir("avi") / "release.avi";
  {
    cv::VideoWriter w(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), kFps,
                      cv::Size(240, 200), true);
    REQUIRE(w.isOpened());
    for (int i = 0; i < frames; ++i) w.write(frame(i, t_release));
  }
  FrameSource src(path.string());
  CHECK_FALSE(src.isSequence());
  CHECK(src.containerFps() == Approx(kFps));
  CameraModel cam;  // fps from the container
  cam.mapping = PlaneMapping::fromScale(kPxPerM);
  cam.resolution = cv::Size(240, 200);
  VideoOptions o;
  o.mode = VideoMode::pile;
  CameraEffects fx;
  const cv::Mat background = scenes::render({}, rig(0), camera(), fx, 1);
  const VideoAnalysis a = analyseVideo(src, cam, background, o);
  std::printf("video: onset frame %d (true %d)\n", a.onset_frame, release);
  CHECK(std::abs(a.onset_frame - release) <= 1);
  REQUIRE(a.frames.size() == size_t(frames));
  // Before release the material is the column: no pile (vertical sides, no sloping flank), so no
  // angle; the frame's status says why.
  for (int i = 0; i < release - 1; ++i) {
    CHECK_FALSE(a.frames[i].measured);
    CHECK(a.frames[i].status.find("not a pile") != std::string::npos);
  }
  // After release the column falls and spreads: a frame measured (one with pile-like flanks) is
  // lower than the column was; the others say why not (the per-frame series of a pile is
  // checked in test_cli.cpp's sequence).
  const PileProfile truth = scenes::envelope(column(0), -0.04, 0.04, 0.25e-3);
  const double column_height = *std::max_element(truth.h.begin(), truth.h.end());
  for (int i = release; i < frames; ++i) {
    const auto& f = a.frames[i];
    CHECK((f.measured || !f.status.empty()));
    if (f.measured) CHECK(f.pile.pile_height < column_height - 1e-3);
  }
  const std::string csv = videoTimeSeriesCsv(a, VideoMode::pile);
  CHECK(csv.rfind("frame,t_s,t_from_event_s,changed_fraction,status,pile_height_mm", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == frames + 1);
}

TEST_CASE("bad recordings: no frames, wrong size, no frame rate", "[vision][video][badinput]") {
  REQUIRE_THROWS_WITH(FrameSource((tempDir("none") / "f_%03d.png").string()),
                      Catch::Contains("no frame of the image sequence"));
  REQUIRE_THROWS_WITH(FrameSource((tempDir("none") / "missing.avi").string()),
                      Catch::Contains("does not exist"));
  const fs::path dir = tempDir("two");
  writeImageAtomically((dir / "f_000.png").string(), cv::Mat(50, 60, CV_8UC3, cv::Scalar::all(90)));
  writeImageAtomically((dir / "f_001.png").string(), cv::Mat(50, 60, CV_8UC3, cv::Scalar::all(90)));
  {
    FrameSource src((dir / "f_%03d.png").string());
    CameraModel cam;
    VideoOptions o;
    o.mode = VideoMode::onset;
    REQUIRE_THROWS_WITH(analyseVideo(src, cam, {}, o), Catch::Contains("frame rate unknown"));
  }
  {
    FrameSource src((dir / "f_%03d.png").string());
    CameraModel cam;
    cam.fps = 100;
    cam.resolution = cv::Size(1920, 1080);
    VideoOptions o;
    o.mode = VideoMode::onset;
    REQUIRE_THROWS_WITH(analyseVideo(src, cam, {}, o), Catch::Contains("60x50"));
  }
}

TEST_CASE("a gap in an image sequence is refused, naming the missing frames",
          "[vision][video][badinput]") {
  const fs::path dir = tempDir("gap");
  const cv::Mat grey(50, 60, CV_8UC3, cv::Scalar::all(90));
  for (int i : {0, 1, 2, 5, 6, 9})
    writeImageAtomically((dir / ("f_00" + std::to_string(i) + ".png")).string(), grey);
  const std::string pattern = (dir / "f_%03d.png").string();
  const std::string f = (dir / "f_").string();
  REQUIRE_THROWS_WITH(
      FrameSource(pattern),
      Catch::Contains("4 frames are missing from the recording: " + f + "003.png .. " + f +
                      "004.png (frames 3-4), " + f + "007.png .. " + f + "008.png (frames 7-8)") &&
          Catch::Contains("the sequence runs from " + f + "000.png to " + f + "009.png"));
  // From frame 5 on (--first-index), 7 and 8 are still missing; 3 and 4 are before it.
  REQUIRE_THROWS_WITH(FrameSource(pattern, 5),
                      Catch::Contains("2 frames are missing") && Catch::Contains("(frames 7-8)"));
  // Filled, the sequence is read whole: all 10 frames, then the end.
  for (int i : {3, 4, 7, 8})
    writeImageAtomically((dir / ("f_00" + std::to_string(i) + ".png")).string(), grey);
  FrameSource src(pattern);
  int frames = 0;
  while (src.next()) ++frames;
  CHECK(frames == 10);
  CHECK(src.framesRead() == 10);
  REQUIRE_THROWS_WITH(FrameSource((dir / "f_%03d_%d.png").string()),
                      Catch::Contains("exactly one %d or %0Nd conversion"));
}

TEST_CASE("synthetic recordings: rendered frames written and read back", "[vision][video]") {
  for (const char* name : {"rec_%03d.png", "rec.avi"}) {
    const fs::path dir = tempDir("writer");
    const std::string target = (dir / name).string();
    {
      RecordingWriter w(target, kFps, cv::Size(240, 200), 1);
      for (int i = 0; i < 6; ++i) w.write(frame(i, (3 - 0.4) / kFps));
      CHECK(w.framesWritten() == 6);
      REQUIRE_THROWS_AS(w.write(cv::Mat(10, 10, CV_8UC3)), Error);
    }
    FrameSource src(target);
    CameraModel cam;
    cam.fps = kFps;
    VideoOptions o;
    o.mode = VideoMode::onset;
    const VideoAnalysis a = analyseVideo(src, cam, {}, o);
    std::printf("recording %s: %zu frames, onset %d (true 3)\n", name, a.frames.size(),
                a.onset_frame);
    CHECK(a.frames.size() == 6);
    CHECK(std::abs(a.onset_frame - 3) <= 1);
  }
  REQUIRE_THROWS_WITH(RecordingWriter((tempDir("writer") / "x.gif").string(), 10, {8, 8}),
                      Catch::Contains("pattern"));
}
