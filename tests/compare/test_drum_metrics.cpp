// The drum metrics against values computed by hand: two straight surfaces a constant offset
// apart (RMSE = the offset), angle differences, and masks with a known share of differing
// pixels.
#include <catch2/catch.hpp>

#include <cmath>

#include "graintwin/compare/drum_metrics.h"
#include "graintwin/core/units.h"

using namespace graintwin;
using namespace graintwin::compare;

namespace {

// h = slope x + offset on x = -40..40 mm every mm.
DrumData line(double slope, double offset, double angle) {
  DrumData d;
  for (int k = -40; k <= 40; ++k) {
    d.surface_x.push_back(k * 1e-3);
    d.surface_h.push_back(slope * k * 1e-3 + offset);
  }
  d.dynamic_angle = angle;
  d.dynamic_angle_u = 0.3 * units::deg;
  d.angle_upper = angle + 0.1;
  d.angle_lower = angle - 0.1;
  d.occupied_fraction = 0.5;
  return d;
}

const Metric& find(const std::vector<Metric>& ms, const std::string& key) {
  for (const Metric& m : ms)
    if (m.key == key) return m;
  FAIL("no metric " << key);
  throw;
}

}  // namespace

TEST_CASE("drum surface RMSE: a constant offset, over the common x only", "[compare][drum]") {
  DrumData e = line(-0.8, 0, 40 * units::deg), s = line(-0.8, 1.5e-3, 40.5 * units::deg);
  // The simulation's surface sampled more finely and over a shorter span: interpolated.
  s.surface_x.clear();
  s.surface_h.clear();
  for (int k = -60; k <= 60; ++k) {
    s.surface_x.push_back(k * 0.25e-3);
    s.surface_h.push_back(-0.8 * k * 0.25e-3 + 1.5e-3);
  }
  const SurfaceRmse r = drumSurfaceRmse(e, s);
  CHECK(r.rmse == Approx(1.5e-3).epsilon(1e-9));
  CHECK(r.points == 31);  // x = -15..15 mm
  std::vector<Metric> ms;
  appendDrumMetrics(ms, e, s, Tolerances{});
  CHECK(find(ms, "drum.surface_rmse_mm").value == Approx(1.5e-3));
  CHECK(find(ms, "drum.surface_rmse_mm").verdict == Verdict::fail);  // tolerance 1 mm
  const Metric& a = find(ms, "drum.dynamic_angle_deg");
  CHECK(a.value == Approx(0.5 * units::deg));
  CHECK(*a.uncertainty == Approx(std::hypot(0.3, 0.3) * units::deg));
  CHECK(a.verdict == Verdict::pass);  // 0.5 deg within the 1 deg tolerance
  CHECK(find(ms, "drum.angle_upper_third_deg").value == Approx(0.5 * units::deg));
  CHECK(find(ms, "drum.fill_fraction").value == Approx(0));
}

TEST_CASE("drum area disagreement: the share of pixels inside either drum that differ",
          "[compare][drum]") {
  DrumPhaseMask a, b;
  a.width = b.width = 10;
  a.height = b.height = 10;
  a.pixel.assign(100, 0);
  b.pixel.assign(100, 0);
  for (int k = 0; k < 60; ++k) a.pixel[k] = b.pixel[k] = 1;  // 60 inside both
  for (int k = 0; k < 30; ++k) a.pixel[k] = 2;               // photo: 30 material
  for (int k = 0; k < 36; ++k) b.pixel[k] = 2;               // simulation: 36
  b.pixel[60] = 1;                                           // one more inside (edge)
  CHECK(drumAreaDisagreement(a, b) == Approx(7.0 / 61));
  DrumPhaseMask c = b;
  c.width = 20;
  c.height = 5;
  CHECK(drumAreaDisagreement(a, c) == -1);
  DrumData e = line(-1, 0, 0.7), s = line(-1, 0, 0.7);
  e.mask = a;
  s.mask = b;
  std::vector<Metric> ms;
  appendDrumMetrics(ms, e, s, Tolerances{});
  CHECK(find(ms, "drum.area_disagreement").value == Approx(7.0 / 61));
  CHECK(find(ms, "drum.area_disagreement").verdict == Verdict::fail);  // over 5 %
}
