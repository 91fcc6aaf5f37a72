// `graintwin vision ...` end to end: files in, JSON on stdout, tables and overlays out.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "commands.h"
#include "drawn_photos.h"
#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/image_io.h"
#include "scenes.h"

using namespace graintwin;
using namespace graintwin::vision;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  const fs::path d =
      fs::temp_directory_path() / ("graintwin_vision_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// Runs `graintwin vision ARGS...`, returns what it printed on stdout.
std::string run(std::vector<std::string> args) {
  CLI::App app{"graintwin"};
  app.require_subcommand(1);
  graintwin::app::addVisionCommands(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  reversed.push_back("vision");
  std::ostringstream out;
  auto* old = std::cout.rdbuf(out.rdbuf());
  try {
    app.parse(reversed);  // CLI11 takes the arguments reversed
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  return out.str();
}

void writePile(const fs::path& photo, const fs::path& background) {
  const auto pile = scenes::conePile(34 * units::deg, 37 * units::deg, 0.040, 1e-3, 3);
  const auto cam = scenes::sideCamera(600, 300, 4000, 1.0, 0.012, 250);
  writeImageAtomically(photo.string(), scenes::render(pile, scenes::slumpWalls(), cam, {}));
  writeImageAtomically(background.string(), scenes::render({}, scenes::slumpWalls(), cam, {}));
}

}  // namespace

TEST_CASE("vision profile: JSON observables, profile CSV and overlay", "[vision][cli]") {
  const fs::path d = tempDir();
  writePile(d / "pile.png", d / "bg.png");
  const std::string out = run({"profile", (d / "pile.png").string(), "--scale", "4", "--background",
                               (d / "bg.png").string(), "-o", (d / "profile.csv").string(),
                               "--overlay", (d / "overlay.png").string()});
  const nlohmann::json j = nlohmann::json::parse(out);
  CHECK(j["angle_left_deg"].get<double>() == Approx(34).margin(0.5));
  CHECK(j["angle_right_deg"].get<double>() == Approx(37).margin(0.5));
  CHECK(j["pile_height_mm"].get<double>() == Approx(40).margin(1));
  CHECK(fs::file_size(d / "profile.csv") > 1000);
  CHECK(loadImage((d / "overlay.png").string()).size() == cv::Size(600, 300));
  // Through a manifest with ingest's keys.
  {
    std::ofstream m(d / "m.toml");
    m << "[camera]\nfps = 500\nresolution_px = [600, 300]\nmm_per_px = 0.25\n";
  }
  const nlohmann::json k = nlohmann::json::parse(
      run({"profile", (d / "pile.png").string(), "--manifest", (d / "m.toml").string(),
           "--background", (d / "bg.png").string()}));
  CHECK(k["angle_of_repose_deg"].get<double>() == Approx(35.5).margin(0.5));
  CHECK(k["column_failed"].is_null());  // no fill height known
  // A 40 mm pile from a column filled to 150 mm has failed; from one filled to 42 mm it has not.
  CHECK(nlohmann::json::parse(
            run({"profile", (d / "pile.png").string(), "--scale", "4", "--background",
                 (d / "bg.png").string(), "--fill-height-mm", "150"}))["column_failed"] == true);
  CHECK(nlohmann::json::parse(
            run({"profile", (d / "pile.png").string(), "--scale", "4", "--background",
                 (d / "bg.png").string(), "--fill-height-mm", "42"}))["column_failed"] == false);
}

TEST_CASE("vision profile: bad input is an InputError with a clear message", "[vision][cli]") {
  const fs::path d = tempDir();
  writePile(d / "pile.png", d / "bg.png");
  REQUIRE_THROWS_WITH(
      run({"profile", (d / "pile.png").string(), "--background", (d / "bg.png").string()}),
      Catch::Contains("no scale"));
  {
    std::ofstream m(d / "wrong.toml");
    m << "[camera]\nfps = 500\nresolution_px = [1920, 1080]\nmm_per_px = 0.25\n";
  }
  REQUIRE_THROWS_WITH(
      run({"profile", (d / "pile.png").string(), "--manifest", (d / "wrong.toml").string()}),
      Catch::Contains("600x300") && Catch::Contains("1920x1080"));
  REQUIRE_THROWS_AS(run({"profile", (d / "bg.png").string(), "--scale", "4", "--background",
                         (d / "bg.png").string()}),
                    InputError);
  REQUIRE_THROWS_WITH(
      run({"profile", (d / "pile.png").string(), "--scale", "4", "--method", "background"}),
      Catch::Contains("--background"));
  REQUIRE_THROWS_WITH(run({"profile", (d / "nope.png").string(), "--scale", "4"}),
                      Catch::Contains("does not exist"));
  // A region outside the 600 x 300 px image is named as given: --roi, or the manifest's key.
  const std::vector<std::string> pile = {"profile", (d / "pile.png").string(), "--background",
                                         (d / "bg.png").string()};
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> args = pile;
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  REQUIRE_THROWS_WITH(run(with({"--scale", "4", "--roi", "100", "0", "600", "300"})),
                      Catch::Contains("'--roi'") && Catch::Contains("[1, 500]") &&
                          Catch::Contains("600 x 300 px image") && !Catch::Contains("camera.roi"));
  {
    std::ofstream m(d / "roi.toml");
    m << "[camera]\nmm_per_px = 0.25\nroi_px = [100, 0, 600, 300]\n";
  }
  REQUIRE_THROWS_WITH(run(with({"--manifest", (d / "roi.toml").string()})),
                      Catch::Contains("'camera.roi_px'") && Catch::Contains("600x300 image"));
  CHECK_NOTHROW(run(with({"--scale", "4", "--roi", "0", "0", "600", "300"})));
}

TEST_CASE("vision video: release frame and time series from an image sequence", "[vision][cli]") {
  const fs::path d = tempDir() / "seq";
  fs::create_directories(d);
  const auto cam = scenes::sideCamera(200, 150, 1500, 1.0, 0.02, 140);
  const auto pile = scenes::conePile(35 * units::deg, 35 * units::deg, 0.03, 2e-3, 4);
  for (int i = 0; i < 10; ++i) {
    // The pile slides 3 mm to the right per frame from frame 6 on.
    scenes::Spheres moved = pile;
    for (auto& c : moved.centres) c.x += i >= 6 ? 0.003 * (i - 5) : 0.0;
    CameraEffects fx;
    fx.noise_sigma = 3.0 / 255;
    fx.noise_seed = i + 1;
    char name[32];
    std::snprintf(name, sizeof name, "f_%03d.png", i);
    writeImageAtomically((d / name).string(),
                         scenes::render(moved, scenes::slumpWalls(), cam, fx, 1));
  }
  writeImageAtomically((d / "bg.png").string(),
                       scenes::render({}, scenes::slumpWalls(), cam, {}, 1));
  const nlohmann::json j = nlohmann::json::parse(
      run({"video", (d / "f_%03d.png").string(), "--scale", "1.5", "--fps", "1000", "--background",
           (d / "bg.png").string(), "-o", (d / "series.csv").string(), "--overlay",
           (d / "last.png").string()}));
  CHECK(j["frames"] == 10);
  CHECK(j["last_frame"]["pile_height_mm"].get<double>() == Approx(30).margin(2));
  CHECK(loadImage((d / "last.png").string()).size() == cv::Size(200, 150));
  CHECK(std::abs(j["release_frame"].get<int>() - 6) <= 1);
  CHECK(j["release_time_s"].get<double>() == Approx(j["release_frame"].get<int>() / 1000.0));
  std::ifstream csv(d / "series.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header.find("angle_of_repose_deg") != std::string::npos);
  REQUIRE_THROWS_WITH(run({"video", (d / "f_%03d.png").string(), "--mode", "onset"}),
                      Catch::Contains("frame rate unknown"));
}

TEST_CASE("vision drum: dynamic angle from an image with the circle found", "[vision][cli]") {
  const fs::path d = tempDir();
  RenderCamera cam;
  cam.width = 420;
  cam.height = 420;
  cam.position = {0, -1.0, 0};
  cam.focal_px = 2400;
  const auto fill = scenes::drumFill(0.075, 30 * units::deg, -0.005, 1.5e-3, 9);
  writeImageAtomically((d / "drum.png").string(),
                       scenes::render(fill, scenes::drumWalls(0.075), cam, {}, 2));
  const nlohmann::json j = nlohmann::json::parse(
      run({"drum", (d / "drum.png").string(), "--scale", "2.4", "--radius-range", "150", "200",
           "-o", (d / "surface.csv").string(), "--overlay", (d / "drum_overlay.png").string()}));
  CHECK(j["dynamic_angle_deg"].get<double>() == Approx(30).margin(1.0));
  CHECK(j["surface_rises_to"] == "right");
  CHECK(fs::exists(d / "drum_overlay.png"));
}

TEST_CASE("vision hopper: drained angle of drawn heaps (OpenCV shapes)", "[vision][cli]") {
  // Two heaps at the walls of a 120 mm hopper, sloping down at 38 deg to a 40 mm opening, drawn
  // 4x supersampled and averaged down (anti-aliased edges), 4 px/mm.
  const fs::path d = tempDir();
  const int ss = 4, w = 600, h = 300;
  const double px_per_mm = 4, base_row = 260, t = std::tan(38 * units::deg);
  cv::Mat big(h * ss, w * ss, CV_8UC3, cv::Scalar(215, 218, 220)), empty = big.clone();
  auto at = [&](double x_mm,
                double z_mm) {  // x from the hopper axis (column 300), z above the base
    return cv::Point(
        static_cast<int>(std::lround(((300 + x_mm * px_per_mm) + 0.5) * ss - 0.5)),
        static_cast<int>(std::lround(((base_row - z_mm * px_per_mm) + 0.5) * ss - 0.5)));
  };
  for (int side : {-1, 1}) {
    const std::vector<cv::Point> heap = {at(side * 20, 0), at(side * 60, 0), at(side * 60, 40 * t)};
    cv::fillConvexPoly(big, heap, cv::Scalar(35, 35, 38));
  }
  cv::Mat img, bg;
  cv::resize(big, img, {w, h}, 0, 0, cv::INTER_AREA);
  cv::resize(empty, bg, {w, h}, 0, 0, cv::INTER_AREA);
  writeImageAtomically((d / "hopper.png").string(), img);
  writeImageAtomically((d / "hopper_bg.png").string(), bg);
  const nlohmann::json j = nlohmann::json::parse(run(
      {"hopper", (d / "hopper.png").string(), "--scale", "4", "--background",
       (d / "hopper_bg.png").string(), "--roi", "64", "20", "472", "250", "--base-row", "260"}));
  CHECK(j["drained_angle_left_deg"].get<double>() == Approx(38).margin(0.3));
  CHECK(j["drained_angle_right_deg"].get<double>() == Approx(38).margin(0.3));
  // The region of interest ends 1 mm inside the walls (x = -59 mm): the highest material in it
  // is (59 - 20) mm x tan 38 deg above the base.
  CHECK(j["crater_depth_mm"].get<double>() == Approx(39 * t).margin(0.3));
}

namespace {

// A drawn photo (drawn_photos.h) written as PNG.
void writeDrawn(const fs::path& path, const drawn::PilePhoto& p) {
  writeImageAtomically(path.string(), drawn::pilePhoto(p));
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("vision profile: a pile on a dark plate with the scale only; the base and one x frame",
          "[vision][cli][base]") {
  const fs::path d = tempDir();
  drawn::PilePhoto p;
  p.left_deg = 30, p.right_deg = 34, p.roll_deg = 1.5, p.light_gradient = 0.3;
  writeDrawn(d / "plate.png", p);
  const std::string out = run({"profile", (d / "plate.png").string(), "--scale", "4"});
  const nlohmann::json j = nlohmann::json::parse(out);
  CHECK(j["angle_left_deg"].get<double>() == Approx(30).margin(0.5));
  CHECK(j["angle_right_deg"].get<double>() == Approx(34).margin(0.5));
  CHECK(j["base"]["method"] == "width_jump");
  CHECK(j["base"]["confidence"].get<double>() >= 0.9);
  CHECK(j["base"]["tilt_deg"].get<double>() == Approx(1.5).margin(0.2));
  // Every x is from the pile axis: the left flank's fit lies left of it, the right one right,
  // both inside the profile's extent.
  const auto& xs = j["profile"]["x_mm"];
  const double x0 = xs.front().get<double>(), x1 = xs.back().get<double>();
  const auto& left = j["flank_fits"]["left"];
  const auto& right = j["flank_fits"]["right"];
  CHECK(left["x_min_mm"].get<double>() < left["x_max_mm"].get<double>());
  CHECK(left["x_max_mm"].get<double>() < 0);
  CHECK(right["x_min_mm"].get<double>() > 0);
  CHECK(left["x_min_mm"].get<double>() > x0);
  CHECK(right["x_max_mm"].get<double>() < x1);
  // Shortest round-trip numbers without rounding noise: --scale 3 prints as 3.
  const std::string three = run({"profile", (d / "plate.png").string(), "--scale", "3"});
  CHECK(three.find("\"px_per_mm\": 3.0\n") != std::string::npos);
  CHECK(three.find("00000000") == std::string::npos);
}

TEST_CASE("vision profile: refusals name the kind of image and what to give", "[vision][cli]") {
  const fs::path d = tempDir();
  drawn::PilePhoto p;
  writeDrawn(d / "ok.png", p);
  drawn::PilePhoto drum;
  drum.drum = true;
  writeDrawn(d / "drum.png", drum);
  REQUIRE_THROWS_WITH(run({"profile", (d / "drum.png").string(), "--scale", "4"}),
                      Catch::Contains("drum photo") && Catch::Contains("vision drum"));
  REQUIRE_THROWS_WITH(run({"hopper", (d / "drum.png").string(), "--scale", "4"}),
                      Catch::Contains("drum photo"));
  // `vision drum` given a pile photo: no drum wall all round any circle.
  REQUIRE_THROWS_AS(run({"drum", (d / "ok.png").string(), "--scale", "4"}), InputError);
  drawn::PilePhoto footless = p;  // foot below the frame, no plate: no base in view
  footless.support = drawn::Support::none;
  footless.base_row = 530;
  writeDrawn(d / "footless.png", footless);
  REQUIRE_THROWS_WITH(
      run({"profile", (d / "footless.png").string(), "--scale", "4"}),
      Catch::Contains("not found with confidence") && Catch::Contains("--base-row"));
  // With the base given it is measured.
  CHECK_NOTHROW(run({"profile", (d / "footless.png").string(), "--scale", "4", "--base-row", "499",
                     "--roi", "0", "0", "800", "500"})
                    .size());
  // A 1 x 1 image is too small (not a --grid-mm problem).
  writeImageAtomically((d / "dot.png").string(), cv::Mat(1, 1, CV_8UC3, cv::Scalar::all(50)));
  REQUIRE_THROWS_WITH(
      run({"profile", (d / "dot.png").string(), "--scale", "4"}),
      Catch::Contains("1 x 1 px") && Catch::Contains("too small") && !Catch::Contains("grid"));
  // An output in a folder that does not exist: refused before any work, naming the option.
  REQUIRE_THROWS_WITH(run({"profile", (d / "ok.png").string(), "--scale", "4", "--overlay",
                           (d / "nowhere" / "o.png").string()}),
                      Catch::Contains("--overlay") && Catch::Contains("does not exist"));
}

TEST_CASE("vision profile: the overlay's text stays inside a narrow image", "[vision][cli]") {
  const fs::path d = tempDir();
  drawn::PilePhoto p;
  p.width = 320, p.height = 240, p.px_per_mm = 2, p.base_row = 190, p.height_mm = 35;
  writeDrawn(d / "narrow.png", p);
  // A base row 12 px off the image's: a long warning on the overlay.
  run({"profile", (d / "narrow.png").string(), "--scale", "2", "--base-row", "202", "--overlay",
       (d / "narrow_overlay.png").string()});
  const cv::Mat o = loadImage((d / "narrow_overlay.png").string());
  // The text is white on a black outline; the backdrop is light grey (215 +- noise): no text
  // pixel in the last 3 columns of the text rows.
  int text_at_edge = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = o.cols - 3; x < o.cols; ++x) {
      const cv::Vec3b c = o.at<cv::Vec3b>(y, x);
      text_at_edge += (c[0] < 120 || c[0] > 240);
    }
  CHECK(text_at_edge == 0);
}

TEST_CASE("vision profile DIR -o OUT_DIR: a JSON and overlay per photo, summary.csv",
          "[vision][cli][batch]") {
  const fs::path d = tempDir() / "batch";
  fs::remove_all(d);
  fs::create_directories(d / "photos");
  drawn::PilePhoto p;
  for (int i = 0; i < 3; ++i) {
    p.left_deg = 30 + i, p.right_deg = 32 + i, p.seed = i + 1;
    writeDrawn(d / "photos" / ("pile_" + std::to_string(i) + ".png"), p);
  }
  drawn::PilePhoto drum;
  drum.drum = true;
  writeDrawn(d / "photos" / "drum.png", drum);
  // One photo refused: everything written, then exit code 2 saying so.
  REQUIRE_THROWS_WITH(
      run({"profile", (d / "photos").string(), "--scale", "4", "-o", (d / "out").string()}),
      Catch::Contains("1 of 4 photos were not measured"));
  const std::string csv = slurp(d / "out" / "summary.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 5);
  CHECK(csv.find("drum.png,refused") != std::string::npos);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "pile_" + std::to_string(i);
    const nlohmann::json j = nlohmann::json::parse(slurp(d / "out" / (name + ".json")));
    CHECK(j["angle_left_deg"].get<double>() == Approx(30 + i).margin(0.5));
    CHECK(j["angle_right_deg"].get<double>() == Approx(32 + i).margin(0.5));
    CHECK(fs::exists(d / "out" / (name + "_overlay.png")));
    CHECK(csv.find(name + ".png,measured") != std::string::npos);
  }
  const nlohmann::json drum_json = nlohmann::json::parse(slurp(d / "out" / "drum.json"));
  CHECK(drum_json["angle_left_deg"].is_null());
  CHECK(drum_json["error"].get<std::string>().find("drum photo") != std::string::npos);
  // A pattern naming the three piles only: all measured.
  const nlohmann::json ok =
      nlohmann::json::parse(run({"profile", (d / "photos" / "pile_*.png").string(), "--scale", "4",
                                 "-o", (d / "out2").string()}));
  CHECK(ok["measured"] == 3);
  CHECK(ok["refused"] == 0);
  // A batch needs -o, and no --overlay / --json of its own.
  REQUIRE_THROWS_WITH(run({"profile", (d / "photos").string(), "--scale", "4"}),
                      Catch::Contains("-o OUT_DIR"));
  REQUIRE_THROWS_WITH(run({"profile", (d / "photos").string(), "--scale", "4", "-o",
                           (d / "out3").string(), "--overlay", (d / "x.png").string()}),
                      Catch::Contains("--overlay"));
}
