// The drum's time-averaged silhouette view against hand-computed values: a sphere covers
// pi r^2 pixels at the view's scale, where the drum frame's +x and +z go in the image (and
// mirrored), and the average over samples is the covered share between the two grey levels.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "graintwin/twin/drum_view.h"

using namespace graintwin;
using namespace graintwin::twin;

namespace {

DrumView view() {
  DrumView v;
  v.size = {200, 200};
  v.centre = {100, 100};
  v.px_per_m = 2000;  // 2 px/mm
  v.radius_px = 90;
  v.empty_level = 240;
  v.material_level = 20;
  return v;
}

sim::rigs::SphereSet sphere(double x, double z, double r) {
  sim::rigs::SphereSet s;
  s.centre.push_back({x, 0.01, z});
  s.radius.push_back(r);
  return s;
}

// Pixels darker than the middle grey.
int darkPixels(const cv::Mat& bgr, cv::Rect roi = {0, 0, 200, 200}) {
  cv::Mat g;
  cv::cvtColor(bgr(roi), g, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(g < 130);
}

}  // namespace

TEST_CASE("drum view: a sphere's silhouette at the scale, in place, mirrored on request",
          "[twin][drum]") {
  DrumViewAverage a(view());
  a.add(sphere(0.02, 0.01, 0.005));  // 10 px radius at (140, 80)
  const cv::Mat img = a.image();
  const int dark = darkPixels(img, {120, 60, 40, 40});
  CHECK(dark == Approx(std::numbers::pi * 100).epsilon(0.03));
  CHECK(darkPixels(img, {40, 60, 40, 40}) == 0);
  CHECK(img.at<cv::Vec3b>(80, 140)[0] == 20);
  CHECK(img.at<cv::Vec3b>(100, 100)[0] == 240);  // empty drum
  CHECK(img.at<cv::Vec3b>(2, 2)[0] == 255);      // outside the drum: white
  DrumView m = view();
  m.mirrored = true;
  DrumViewAverage b(m);
  b.add(sphere(0.02, 0.01, 0.005));
  CHECK(b.image().at<cv::Vec3b>(80, 60)[0] == 20);  // x = +20 mm on the image's left
}

TEST_CASE("drum view: the average is the covered share of the samples", "[twin][drum]") {
  DrumViewAverage a(view());
  a.add(sphere(0, 0, 0.005));
  a.add(sphere(0, 0, 0.005));
  a.add(sphere(0.03, 0, 0.005));
  a.add(sphere(0.03, 0, 0.005));
  DrumViewAverage other(view());
  other.add(sphere(0, 0, 0.005));
  a.merge(other);
  CHECK(a.samples() == 5);
  const cv::Mat img = a.image();
  // At the centre: covered in 3 of 5 samples; at x = 30 mm in 2 of 5.
  CHECK(img.at<cv::Vec3b>(100, 100)[0] == Approx(240 + 0.6 * (20 - 240)).margin(1));
  CHECK(img.at<cv::Vec3b>(100, 160)[0] == Approx(240 + 0.4 * (20 - 240)).margin(1));
}
