// Rotating drum (drum_surface.h, drum_run.h): the free-surface extraction returns the known angle
// of spheres packed into a drum segment below a tilted line; a small, coarse drum run (a few
// hundred particles) shows a positive dynamic angle that rises with the rolling friction.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/sim/rigs/drum_run.h"
#include "graintwin/sim/rigs/rig_file.h"
#include "sim_test_util.h"

using namespace graintwin;
using namespace graintwin::sim;
using namespace graintwin::sim::rigs;

namespace {

const std::string kRoot = GRAINTWIN_SOURCE_DIR;
const std::string kDrum = kRoot + "/datasets/rigs/drum-84mm.toml";
const std::string kDry = kRoot + "/datasets/materials/washed-coal-dry.toml";
constexpr double kDeg = std::numbers::pi / 180;

// Spheres of radius r packed on a hexagonal lattice (in x-z) whose rows run parallel to the line
// h = tan(angle) x + c, the top row touching it from below, inside the drum of radius R.
SphereSet segmentBelowLine(double R, double r, double angle, double c) {
  SphereSet s;
  const Vec3 along{std::cos(angle), 0, std::sin(angle)}, up{-std::sin(angle), 0, std::cos(angle)};
  const Vec3 on_line{0, 0, c};  // a point of the line
  for (int j = 0; j <= 200; ++j)
    for (int i = -200; i <= 200; ++i) {
      const double u = 2 * r * i + ((j % 2 != 0) ? r : 0.0), v = -r - j * std::sqrt(3.0) * r;
      const Vec3 p = on_line + u * along + v * up;
      if (std::hypot(p.x, p.z) > R - r) continue;
      s.centre.push_back({p.x, 0.01, p.z});
      s.radius.push_back(r);
    }
  return s;
}

// A coarse drum (about 210 spheres) in the rolling regime: 10 rpm, a quarter turn to settle and
// a quarter turn averaged. Its mantle is of the particle material, rough as GranuDrum's: on
// smooth perspex a bed of high rolling friction slides round as a block and its angle is the
// wall's (seen at 30 rpm: mu_r 0.3 flatter than 0.02).
DrumMeasurement smallDrum(const std::vector<std::string>& overrides) {
  std::vector<std::string> o = {"particles.size_scale=6",
                                "drum.material=particle",
                                "fill.fraction=0.4",
                                "rpm=10",
                                "fill.settle_time_s=0.15",
                                "measure.settle_time_s=1.5",
                                "measure.window_s=1.5",
                                "measure.sample_interval_s=0.1",
                                "run.threads=1"};
  o.insert(o.end(), overrides.begin(), overrides.end());
  const RigInputs<DrumRigDef> in = loadRigInputs(kDrum, kDry, o, readDrumRig);
  return runDrum(buildDrumScene(in.rig, in.material), in.rig);
}

}  // namespace

TEST_CASE("drum free surface: the angle of a segment below a tilted line", "[rigs][drum]") {
  const double R = 0.042, r = 2.5e-3;
  for (double angle_deg : {20.0, 35.0, 45.0})
    for (double c : {0.0, -0.01}) {
      const double angle = angle_deg * kDeg;
      const SphereSet s = segmentBelowLine(R, r, angle, c);
      const DrumSurface d = measureDrumSurface(s, R, 1e-3, 0.5);
      INFO(angle_deg << " deg, c " << c << ": measured " << d.angle / kDeg << " deg over "
                     << d.points << " points");
      GT_REPORT("drum synthetic " << angle_deg << " deg, c " << c << ": " << d.angle / kDeg);
      REQUIRE(d.valid);
      CHECK(std::abs(d.angle - angle) < 1 * kDeg);
      CHECK(d.rises_to_right);
      // The envelope of the top row lies within one diameter below the line.
      for (size_t k = 0; k < d.x.size(); ++k)
        if (!std::isnan(d.h[k]) && d.x[k] > d.fit_x_min && d.x[k] < d.fit_x_max) {
          CHECK(d.h[k] < std::tan(angle) * d.x[k] + c + 1e-9);
          CHECK(d.h[k] > std::tan(angle) * d.x[k] + c - 2 * r / std::cos(angle));
        }
      // Mirrored: falls to the right, same magnitude.
      SphereSet m = s;
      for (Vec3& p : m.centre) p.x = -p.x;
      const DrumSurface dm = measureDrumSurface(m, R, 1e-3, 0.5);
      CHECK(dm.angle == Approx(d.angle).margin(0.2 * kDeg));
      CHECK_FALSE(dm.rises_to_right);
    }
  // Particles in flight are not part of the bed.
  SphereSet s = segmentBelowLine(R, r, 30 * kDeg, 0);
  const size_t bed = s.centre.size();
  s.centre.push_back({0, 0.01, 0.03});
  s.radius.push_back(r);
  CHECK(bedSpheres(s, R, 0.2e-3).centre.size() == bed);
  // A pair in flight (two members of one clump touching each other) is not either.
  std::vector<std::int64_t> body(s.centre.size());
  for (size_t k = 0; k < body.size(); ++k) body[k] = static_cast<std::int64_t>(k);
  body.back() = -1;
  s.centre.push_back({2 * r, 0.01, 0.03});
  s.radius.push_back(r);
  body.push_back(-1);
  CHECK(bedSpheres(s, R, 0.2e-3).centre.size() == bed + 2);  // as spheres they touch
  CHECK(bedSpheres(s, R, 0.2e-3, body).centre.size() == bed);
  // One clump of every sphere, a member of it at the wall: kept whole.
  const SphereSet top = bedSpheres(s, R, 3e-3, std::vector<std::int64_t>(s.centre.size(), 7));
  CHECK(top.centre.size() == s.centre.size());
}

TEST_CASE("drum: a small run's dynamic angle is positive and rises with mu_r", "[rigs][drum]") {
  const DrumMeasurement low = smallDrum({"mu_r=0.02"});
  const DrumMeasurement high = smallDrum({"mu_r=0.3"});
  INFO("mu_r 0.02: " << low.dynamic_angle / kDeg << " +- " << low.dynamic_angle_std / kDeg
                     << " deg; mu_r 0.3: " << high.dynamic_angle / kDeg << " +- "
                     << high.dynamic_angle_std / kDeg << " deg; " << low.particles << " particles");
  GT_REPORT("drum small run (" << low.particles << " spheres, 30 rpm): mu_r 0.02 "
                               << low.dynamic_angle / kDeg << " +- " << low.dynamic_angle_std / kDeg
                               << " deg, mu_r 0.3 " << high.dynamic_angle / kDeg << " +- "
                               << high.dynamic_angle_std / kDeg << " deg");
  CHECK(low.poured);
  CHECK(low.particles > 100);
  CHECK(low.particles < 600);
  CHECK(low.samples >= 10);
  CHECK(low.dynamic_angle > 5 * kDeg);
  // Seen over seven realisations (Verlet skins 0.2-0.8 r_max reorder the sums): 4.5-13 deg.
  CHECK(high.dynamic_angle > low.dynamic_angle + 3 * kDeg);
  // The drum turns about +y: the material is carried up on the -x side.
  CHECK_FALSE(high.rises_to_right);
}
