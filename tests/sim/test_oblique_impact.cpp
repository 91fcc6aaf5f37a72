// Oblique impact on a plane in gross sliding: the rigid-body result
//   v_t' = v_t - mu (1 + e) v_n,   omega' = 5/2 mu (1 + e) v_n / R
// (tangential impulse mu times the normal impulse (1 + e) m v_n; angular impulse R times it,
// I = 2/5 m R^2). The contact slides throughout when the contact point never stops:
// v_t - 7/2 mu (1 + e) v_n > 0, i.e. tan(impact angle) = v_t / v_n > 7/2 mu (1 + e).
//
// Two physical reasons keep the parameters in the range where the rigid-body formula applies:
// - the torque arm is R - delta/2, not R: the stiff glass set keeps delta_max / R at 0.2 %, and
//   the soft set is run at 0.1 m/s (delta_max / R = 1 %, about 0.3 % on the mean arm);
// - the Hertz-Mindlin damping makes the normal force tensile at the end of the contact (which
//   is what makes the restitution exactly e), and the Coulomb cap of physics.md is mu |F_n|: in
//   that tensile phase friction still acts, so the tangential impulse is mu int |F_n| dt, more than
//   mu (1 + e) m v_n by 0.2 % at e = 0.9 but 1.1 % at e = 0.78 and 6.7 % at e = 0.5 (integrated
//   from the continuum equation of motion). The rigid-body comparison within 2 % is therefore
//   made at e >= 0.9 (see /work/notes/engine-bugs.md for the convention question).
#include <catch2/catch.hpp>

#include "impact_util.h"

using namespace gt_test;

namespace {

void checkOblique(const MaterialDef& m, double vn, double vt, double mu, double e) {
  REQUIRE(vt / vn > 3.5 * mu * (1 + e));  // gross sliding throughout
  ImpactSetup s;
  s.sphere_material = s.other_material = m;
  s.normal_speed = vn;
  s.tangential_speed = vt;
  s.mu_s = mu;
  s.restitution = e;
  s.steps_per_contact = 400;
  const ImpactResult r = runImpact(s);
  const double vt_expected = vt - mu * (1 + e) * vn;
  const double w_expected = 2.5 * mu * (1 + e) * vn / s.radius;
  INFO(m.name << ", v_n " << vn << ", v_t " << vt << ", mu " << mu << ", e " << e << ": v_t' "
              << r.velocity.x << " (analytic " << vt_expected << "), omega_y' " << r.omega.y
              << " (analytic " << w_expected << "), v_n' " << r.velocity.z);
  GT_REPORT("oblique " << m.name << " v_n " << vn << " v_t " << vt << " mu " << mu << " e " << e << ": v_t' "
                       << r.velocity.x << " vs " << vt_expected << " (" << 100 * (r.velocity.x / vt_expected - 1)
                       << " %), omega' " << r.omega.y << " vs " << w_expected << " ("
                       << 100 * (r.omega.y / w_expected - 1) << " %)");
  CHECK(relErr(r.velocity.x, vt_expected) < 0.02);
  // Friction on the contact point (opposing +x) spins the sphere about +y.
  CHECK(relErr(r.omega.y, w_expected) < 0.02);
  CHECK(std::abs(r.velocity.y) < 1e-12);
  CHECK(std::abs(r.omega.x) + std::abs(r.omega.z) < 1e-9);
  // Still sliding at separation: the contact point moves forward.
  CHECK(r.velocity.x - s.radius * r.omega.y > 0);
  CHECK(relErr(r.velocity.z, e * vn) < 0.01);
}

}  // namespace

TEST_CASE("oblique impact in gross sliding matches the rigid-body result", "[sim][verify][oblique]") {
  checkOblique(glassMaterial(), 1.0, 5.0, 0.3, 0.9);
  checkOblique(glassMaterial(), 1.0, 5.0, 0.5, 0.95);
  checkOblique(glassMaterial(), 0.5, 4.0, 0.4, 0.9);
  checkOblique(softMaterial(), 0.1, 0.6, 0.3, 0.9);
}

TEST_CASE("oblique impact at low restitution: friction acts through the tensile end phase",
          "[sim][verify][oblique]") {
  // Documents the Coulomb-cap convention mu |F_n| (physics.md; LAMMPS and LIGGGHTS alike): at
  // e = 0.5 the tangential impulse is mu int |F_n| dt = 1.0670 mu (1 + e) m v_n, the factor
  // integrated from the continuum normal equation of motion m x'' = -k x^1.5 - c x^0.25 x'
  // (independent of speed and material). If the cap convention changes, this test says so.
  const double vn = 1.0, vt = 5.0, mu = 0.3, e = 0.5, factor = 1.0670;
  ImpactSetup s;
  s.sphere_material = s.other_material = glassMaterial();
  s.normal_speed = vn;
  s.tangential_speed = vt;
  s.mu_s = mu;
  s.restitution = e;
  s.steps_per_contact = 400;
  const ImpactResult r = runImpact(s);
  const double w_rigid = 2.5 * mu * (1 + e) * vn / s.radius;
  GT_REPORT("oblique e 0.5: omega' / rigid-body value " << r.omega.y / w_rigid << " (continuum with mu |F_n|: "
                                                         << factor << "), (v_t - v_t') / (mu (1+e) v_n) "
                                                         << (vt - r.velocity.x) / (mu * (1 + e) * vn));
  CHECK(relErr(r.omega.y / w_rigid, factor) < 0.005);
  CHECK(relErr((vt - r.velocity.x) / (mu * (1 + e) * vn), factor) < 0.005);
}
