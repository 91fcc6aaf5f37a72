// The base found from the image alone on drawn lab photos (a plate as dark as the pile, a base
// pipe, a bright backdrop, a rolled camera, uneven light), with only the scale given; the
// refusals: no confident base, a drum photo, an empty rig, a pile cut by the frame; and a base
// row given that the image contradicts.
#include <catch2/catch.hpp>

#include <cstdio>

#include "drawn_photos.h"
#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/vision/pile_image.h"

using namespace graintwin;
using namespace graintwin::vision;

namespace {

CameraModel scaleOnly(double px_per_mm) {
  CameraModel m;
  m.mapping = PlaneMapping::fromScale(px_per_mm / units::mm);
  return m;
}

PileImageOptions otsu() {
  PileImageOptions o;
  o.segmentation.method = SegmentationMethod::otsu;
  return o;
}

PileImageResult measure(const drawn::PilePhoto& p, const CameraModel& cam) {
  return measurePileImage(drawn::pilePhoto(p), {}, cam, otsu());
}

PileImageResult measure(const drawn::PilePhoto& p) {
  return measure(p, scaleOnly(p.px_per_mm));
}

void report(const char* what, const PileImageResult& r) {
  std::printf("%s: left %.3f right %.3f deg, height %.2f mm, base %s row %.2f conf %.2f\n", what,
              r.observables.left.angle / units::deg, r.observables.right.angle / units::deg,
              r.observables.pile_height / units::mm, baseMethodName(r.base.method),
              r.base.rowAt(r.axis_base_px.x), r.base.confidence);
}

void requireAngles(const PileImageResult& r, const drawn::PilePhoto& p, double tol_deg) {
  REQUIRE(r.observables.left.valid);
  REQUIRE(r.observables.right.valid);
  CHECK(r.observables.left.angle / units::deg == Approx(p.left_deg).margin(tol_deg));
  CHECK(r.observables.right.angle / units::deg == Approx(p.right_deg).margin(tol_deg));
}

}  // namespace

TEST_CASE("base plate as dark as the pile: found by the width jump, angles within 0.5 deg",
          "[vision][base]") {
  drawn::PilePhoto p;  // plate wider than the image, 45 grey like the pile, backdrop 215
  const PileImageResult r = measure(p);
  report("plate", r);
  CHECK(r.base.method == BaseMethod::width_jump);
  CHECK(r.base.confidence >= 0.9);
  CHECK(r.base.rowAt(r.axis_base_px.x) == Approx(p.base_row).margin(1.0));
  CHECK(r.observables.pile_height / units::mm == Approx(p.height_mm).margin(0.5));
  requireAngles(r, p, 0.5);
  // The flanks end at the toes, not at the image's sides: no "touches the side" warning.
  for (const auto& w : r.observables.warnings) CHECK(w.find("touches") == std::string::npos);
  // Asymmetric, off centre, on a plate that ends 15 mm beyond the left toe (too little to tell
  // from the pile's own foot: that side is not believed) and 45 mm beyond the right one.
  p.left_deg = 28, p.right_deg = 36, p.apex_x_mm = -5, p.plate_width_mm = 190;
  const PileImageResult a = measure(p);
  report("plate, asymmetric", a);
  CHECK(a.base.method == BaseMethod::width_jump);
  CHECK(a.base.confidence == Approx(0.6));
  CHECK(a.base.rowAt(a.axis_base_px.x) == Approx(p.base_row).margin(1.0));
  requireAngles(a, p, 0.5);
}

TEST_CASE("camera rolled 1-2 deg and uneven light: the plate's edge measures the roll",
          "[vision][base]") {
  for (const double roll : {1.0, -2.0}) {
    drawn::PilePhoto p;
    p.roll_deg = roll;
    p.light_gradient = 0.35;
    p.noise_sigma = 4;
    p.seed = 7;
    const PileImageResult r = measure(p);
    report(roll > 0 ? "roll +1 deg" : "roll -2 deg", r);
    CHECK(r.base.method == BaseMethod::width_jump);
    const double tilt =
        std::atan2(r.base.right_px.y - r.base.left_px.y, r.base.right_px.x - r.base.left_px.x) /
        units::deg;
    CHECK(tilt == Approx(roll).margin(0.2));
    requireAngles(r, p, 0.5);
  }
}

TEST_CASE("base pipe under the pile: the flanks end at its rim", "[vision][base]") {
  drawn::PilePhoto p;
  p.support = drawn::Support::pipe;
  p.plate_mm = 200;  // the pipe runs out of the image at the bottom
  p.base_row = 260;
  p.roll_deg = 1.5;
  p.light_gradient = 0.25;
  const PileImageResult r = measure(p);
  report("pipe", r);
  CHECK(r.base.method == BaseMethod::flank_end);
  CHECK(r.base.confidence >= 0.9);
  CHECK(r.observables.pile_height / units::mm == Approx(p.height_mm).margin(0.6));
  requireAngles(r, p, 0.5);
}

TEST_CASE("a pile on a bright board (not segmented): the toes, as before", "[vision][base]") {
  drawn::PilePhoto p;
  p.support = drawn::Support::none;
  p.left_deg = 35, p.right_deg = 30;
  const PileImageResult r = measure(p);
  report("toes", r);
  CHECK(r.base.method == BaseMethod::toes);
  requireAngles(r, p, 0.5);
}

TEST_CASE("a base row given that the image contradicts is warned about", "[vision][base]") {
  drawn::PilePhoto p;
  CameraModel cam = scaleOnly(p.px_per_mm);
  cam.base_row = p.base_row;  // right: no warning
  const PileImageResult ok = measure(p, cam);
  CHECK(ok.base.method == BaseMethod::given);
  for (const auto& w : ok.observables.warnings) CHECK(w.find("disagrees") == std::string::npos);
  requireAngles(ok, p, 0.5);
  cam.base_row = p.base_row + 30;  // the plate's bottom edge: the wrong base
  const PileImageResult off = measure(p, cam);
  bool warned = false;
  for (const auto& w : off.observables.warnings) warned |= w.find("disagrees") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("no confident base, the wrong kind of image: refused, never an angle", "[vision][base]") {
  drawn::PilePhoto p;
  // The pile's foot below the bottom of the frame (no plate, no pipe): no base in view.
  p.support = drawn::Support::none;
  p.base_row = 530;
  REQUIRE_THROWS_WITH(measure(p), Catch::Contains("base") && Catch::Contains("--base-row"));
  // Cut by the side of the frame and by its top.
  drawn::PilePhoto side;
  side.apex_x_mm = -70;
  REQUIRE_THROWS_WITH(measure(side), Catch::Contains("cut by the left side of the frame"));
  drawn::PilePhoto top;
  top.height_mm = 100;
  top.left_deg = top.right_deg = 60;
  REQUIRE_THROWS_WITH(measure(top), Catch::Contains("cut by the top of the frame"));
  // An empty rig: the plate alone.
  drawn::PilePhoto empty;
  empty.height_mm = 0;
  REQUIRE_THROWS_WITH(measure(empty), Catch::Contains("not a pile"));
  // A drum's charge.
  drawn::PilePhoto drum;
  drum.drum = true;
  REQUIRE_THROWS_WITH(measure(drum), Catch::Contains("drum photo"));
}
