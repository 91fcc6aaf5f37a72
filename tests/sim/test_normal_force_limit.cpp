// The normal-force limit (InteractionDef::limit_normal_force, physics.md "Normal-force limit"):
// the damping never makes the normal force attractive, the damping ratio is recalibrated so that
// the restitution is still e, and with it the tangential impulse of a contact sliding throughout
// is mu (1 + e) m* v_n, the rigid-body value of Chung & Ooi's benchmark (Granular Matter 13,
// 2011, 643-656), tests 6 and 7: R 0.1 m aluminium-alloy spheres (E 70 GPa, nu 0.33, 2699
// kg/m^3), e 0.5, mu 0.4, normal speed 0.2 m/s, with spin, in gross sliding. Without the limit
// both come out 6.7 % high (test_oblique_impact.cpp says why).
#include <catch2/catch.hpp>

#include "graintwin/sim/contact/limited_damping.h"
#include "impact_util.h"

using namespace gt_test;

namespace {

MaterialDef aluminiumAlloy() {
  return material("aluminium", 7.0e10, 0.33, 2699);
}
MaterialDef rigidPlane() {
  return material("rigid", 1e16, 0.33, 7800);
}

constexpr double kRadius = 0.1, kNormalSpeed = 0.2, kMu = 0.4, kRestitution = 0.5;

// Rigid-body changes of one sphere in gross sliding: the impulse per unit mass `j` [m/s] along
// +x (against the slip), the change of v_x [m/s] and of omega_y [rad/s] (I = 2/5 m R^2, the
// contact point at -R z from the centre).
struct SlidingChange {
  double velocity, spin;
};
SlidingChange slidingChange(double slip, double impulse_per_mass) {
  const double j = slip > 0 ? -impulse_per_mass : impulse_per_mass;
  return {j, -2.5 / kRadius * j};
}

ImpactSetup chungOoiSetup(bool limit) {
  ImpactSetup s;
  s.sphere_material = aluminiumAlloy();
  s.radius = kRadius;
  s.normal_speed = kNormalSpeed;
  s.mu_s = kMu;
  s.restitution = kRestitution;
  s.steps_per_contact = 400;
  s.limit_normal_force = limit;
  return s;
}

}  // namespace

TEST_CASE("the limited law's damping ratio gives back the restitution", "[sim][kernel][limit]") {
  CHECK(limitedDampingRatio(1.0) == 0.0);
  // Plain damping ratio, force cut at zero: an independent Runge-Kutta integration at step 1e-5
  // gives 0.55028317 at e 0.5, 0.25272938 at e 0.1 and 0.90202607 at e 0.9.
  CHECK(limitedHertzRestitution(dampingRatio(0.5)) == Approx(0.55028317).epsilon(1e-7));
  CHECK(limitedHertzRestitution(dampingRatio(0.1)) == Approx(0.25272938).epsilon(1e-7));
  CHECK(limitedHertzRestitution(dampingRatio(0.9)) == Approx(0.90202607).epsilon(1e-7));
  for (double e : {0.05, 0.1, 0.3, 0.5, 0.55, 0.7, 0.9, 0.98}) {
    const double beta = limitedDampingRatio(e);
    INFO("e " << e << ": beta " << beta << " (unlimited " << dampingRatio(e) << ")");
    CHECK(beta < dampingRatio(e));  // more damping than the unlimited law needs
    CHECK(limitedHertzRestitution(beta) == Approx(e).epsilon(1e-6));
  }
}

TEST_CASE("with the limit the normal force never pulls; cohesion keeps its pull",
          "[sim][kernel][limit]") {
  HertzMindlinCoefficients c;
  c.E_star = effectiveYoungsModulus(1e7, 0.35, 1e7, 0.35);
  c.G_star = effectiveShearModulus(1e7, 0.35, 1e7, 0.35);
  c.beta = c.beta_t = dampingRatio(0.3);
  const Vec3 n{0, 0, 1}, separating{0, 0, 2.0};
  const double delta = 1e-6, R = 1.25e-3, m = 5e-5, dt = 1e-6;
  Vec3 shear;
  REQUIRE(hertzMindlin(c, delta, n, separating, R, m, dt, shear).normal < 0);  // damping pulls
  c.min_normal = 0;
  CHECK(hertzMindlin(c, delta, n, separating, R, m, dt, shear).normal == 0.0);
  const Vec3 approaching{0, 0, -2.0};
  CHECK(hertzMindlin(c, delta, n, approaching, R, m, dt, shear).normal > 0);

  using Evaluator = ContactEvaluator<RollingNone, CohesionLinear>;
  InteractionCoefficients ic;
  ic.hertz = c;
  ic.cohesion_energy_density = 1e5;
  ContactInput in;
  in.n = n;
  in.delta = delta;
  in.radius_i = in.radius_j = 2.5e-3;
  in.R_star = R;
  in.m_star = m;
  in.v_rel = separating;
  Vec3 rolling;
  const ContactOutput out = Evaluator::evaluate(ic, in, dt, {&shear, &rolling});
  const double pull = linearCohesionForce(1e5, 2 * R, delta);
  CHECK(out.normal_force == Approx(-pull).epsilon(1e-12));
}

TEST_CASE("with the limit the restitution is still e, sphere-plane and sphere-sphere",
          "[sim][verify][limit]") {
  for (double e : {0.1, 0.5, 0.9}) {
    for (double other_radius : {0.0, 2.5e-3}) {
      ImpactSetup s;
      s.restitution = e;
      s.normal_speed = 1.0;
      s.other_radius = other_radius;
      s.steps_per_contact = 400;
      s.limit_normal_force = true;
      const ImpactResult r = runImpact(s);
      const double ratio = r.rebound_normal / s.normal_speed;
      GT_REPORT("limited restitution " << (other_radius > 0 ? "sphere-sphere" : "sphere-plane")
                                       << " e " << e << ": ratio " << ratio << " ("
                                       << 100 * (ratio / e - 1) << " %)");
      INFO("e " << e << ", other radius " << other_radius << ": ratio " << ratio);
      CHECK(relErr(ratio, e) < (e < 0.2 ? 0.01 : 0.003));
    }
  }
}

TEST_CASE("Chung & Ooi test 6: spinning sphere on a plane in gross sliding, within 1 %",
          "[sim][verify][limit][chung_ooi]") {
  // Slip speeds of the contact point from 0.6 to 2 m/s, either way: gross sliding needs more than
  // 7/2 mu (1 + e) v_n = 0.42 m/s.
  for (const auto& [vt, spin] : {std::pair{0.0, 6.0}, {0.0, -12.0}, {0.4, 20.0}, {-0.3, -8.0}}) {
    for (bool limit : {true, false}) {
      ImpactSetup s = chungOoiSetup(limit);
      s.other_material = rigidPlane();
      s.tangential_speed = vt;
      s.spin = {0, spin, 0};
      const double slip = vt - kRadius * spin;
      REQUIRE(std::abs(slip) > 3.5 * kMu * (1 + kRestitution) * kNormalSpeed);
      const ImpactResult r = runImpact(s);
      const SlidingChange expect = slidingChange(slip, kMu * (1 + kRestitution) * kNormalSpeed);
      const double dv = r.velocity.x - vt, dw = r.omega.y - spin;
      GT_REPORT("Chung-Ooi 6 " << (limit ? "limited" : "unlimited") << " v_t " << vt << " omega "
                               << spin << ": dv_t " << dv << " vs " << expect.velocity << " ("
                               << 100 * (dv / expect.velocity - 1) << " %), domega " << dw << " vs "
                               << expect.spin << " (" << 100 * (dw / expect.spin - 1) << " %)");
      INFO((limit ? "limited" : "unlimited")
           << ", v_t " << vt << ", omega " << spin << ": dv " << dv << " (" << expect.velocity
           << "), domega " << dw << " (" << expect.spin << "), rebound " << r.rebound_normal);
      if (limit) {
        CHECK(relErr(dv, expect.velocity) < 0.01);
        CHECK(relErr(dw, expect.spin) < 0.01);
        CHECK(relErr(r.rebound_normal, kRestitution * kNormalSpeed) < 0.005);
      } else {  // the tensile end phase's friction, as test_oblique_impact.cpp documents
        CHECK(relErr(dv / expect.velocity, 1.067) < 0.005);
        CHECK(relErr(dw / expect.spin, 1.067) < 0.005);
      }
    }
  }
}

TEST_CASE("Chung & Ooi test 7: two identical spinning spheres in gross sliding, within 1 %",
          "[sim][verify][limit][chung_ooi]") {
  // Relative slip of the contact points v_t - R (omega_1 + omega_2), in gross sliding beyond 0.42
  // m/s; the impulse per unit mass is mu (1 + e) m* v_n / m = mu (1 + e) v_n / 2.
  for (const auto& [spin1, spin2] : {std::pair{6.0, 0.0}, {-5.0, -5.0}, {12.0, -4.0}}) {
    ImpactSetup s = chungOoiSetup(true);
    s.other_material = aluminiumAlloy();
    s.other_radius = kRadius;
    s.spin = {0, spin1, 0};
    s.other_spin = {0, spin2, 0};
    const double slip = -kRadius * (spin1 + spin2);
    REQUIRE(std::abs(slip) > 3.5 * kMu * (1 + kRestitution) * kNormalSpeed);
    const ImpactResult r = runImpact(s);
    const SlidingChange expect = slidingChange(slip, 0.5 * kMu * (1 + kRestitution) * kNormalSpeed);
    const double dv1 = r.velocity.x, dv2 = r.other_velocity.x;
    const double dw1 = r.omega.y - spin1, dw2 = r.other_omega.y - spin2;
    GT_REPORT("Chung-Ooi 7 omega " << spin1 << ", " << spin2 << ": dv " << dv1 << " vs "
                                   << expect.velocity << " (" << 100 * (dv1 / expect.velocity - 1)
                                   << " %), domega " << dw1 << " vs " << expect.spin << " ("
                                   << 100 * (dw1 / expect.spin - 1) << " %)");
    INFO("omega " << spin1 << ", " << spin2 << ": dv " << dv1 << ", " << dv2 << " ("
                  << expect.velocity << "), domega " << dw1 << ", " << dw2 << " (" << expect.spin
                  << ")");
    CHECK(relErr(dv1, expect.velocity) < 0.01);
    CHECK(relErr(-dv2, expect.velocity) < 0.01);  // the second sphere takes the opposite impulse
    CHECK(relErr(dw1, expect.spin) < 0.01);       // the same torque about y on both (physics.md)
    CHECK(relErr(dw2, expect.spin) < 0.01);
    CHECK(relErr(r.rebound_normal, kRestitution * kNormalSpeed) < 0.005);
  }
}
