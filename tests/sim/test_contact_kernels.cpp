// Unit tests of the contact kernels (hertz_mindlin.h, rolling_*.h) against hand-computed values
// and the defining inequalities of physics.md.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "graintwin/sim/contact/contact_evaluator.h"

using namespace graintwin;
using namespace graintwin::sim;

TEST_CASE("effective moduli follow physics.md", "[sim][kernel]") {
  // Hand-computed: 1/E* = 2 (1 - 0.35^2) / 1e7  ->  E* = 5.698005698e6 Pa.
  CHECK(effectiveYoungsModulus(1e7, 0.35, 1e7, 0.35) == Approx(5.698005698e6).epsilon(1e-9));
  // 1/E* = 0.8775/1e7 + 0.9516/7e10  ->  E* = 1.1394246192e7 Pa (soft on glass).
  CHECK(effectiveYoungsModulus(1e7, 0.35, 7e10, 0.22) == Approx(1.1394246192e7).epsilon(1e-9));
  CHECK(effectiveYoungsModulus(7e10, 0.22, 1e7, 0.35) == Approx(1.1394246192e7).epsilon(1e-9));
  // 1/G* = 2 * 2 (2 - 0.35)(1 + 0.35) / 1e7  ->  G* = 1.1223344557e6 Pa.
  CHECK(effectiveShearModulus(1e7, 0.35, 1e7, 0.35) == Approx(1.1223344557e6).epsilon(1e-9));
  // 1/G* = 2 (1.65)(1.35)/1e7 + 2 (1.78)(1.22)/7e10  ->  G* = 2.2443563351e6 Pa.
  CHECK(effectiveShearModulus(1e7, 0.35, 7e10, 0.22) == Approx(2.2443563351e6).epsilon(1e-9));
}

TEST_CASE("dampingRatio is ln e / sqrt(ln^2 e + pi^2)", "[sim][kernel]") {
  CHECK(dampingRatio(1.0) == 0.0);
  CHECK(dampingRatio(0.5) == Approx(-0.2154537620).epsilon(1e-9));
  CHECK(dampingRatio(0.1) == Approx(-0.5911550338).epsilon(1e-9));
  CHECK(dampingRatio(0.9) == Approx(-0.0335184491).epsilon(1e-8));
  // Monotonic: more dissipation for lower restitution.
  CHECK(dampingRatio(0.3) < dampingRatio(0.55));
}

TEST_CASE("hertzNormalForce is 4/3 E* sqrt(R*) delta^1.5", "[sim][kernel]") {
  // 4/3 * 5e6 * sqrt(1e-3) * (1e-5)^1.5 = 6.6666...e-3 N.
  CHECK(hertzNormalForce(5e6, 1e-3, 1e-5) == Approx(6.666666667e-3).epsilon(1e-9));
  CHECK(hertzNormalForce(5e6, 1e-3, 0.0) == 0.0);
  // Scaling delta by 4 scales the force by 8.
  CHECK(hertzNormalForce(5e6, 1e-3, 4e-5) == Approx(8 * hertzNormalForce(5e6, 1e-3, 1e-5)));
}

namespace {

HertzMindlinCoefficients coefficients(double e, double mu) {
  HertzMindlinCoefficients c;
  c.E_star = effectiveYoungsModulus(1e7, 0.35, 1e7, 0.35);
  c.G_star = effectiveShearModulus(1e7, 0.35, 1e7, 0.35);
  c.beta = c.beta_t = dampingRatio(e);
  c.mu_s = mu;
  return c;
}

}  // namespace

TEST_CASE("Hertz-Mindlin normal force: elastic part and damping opposing approach", "[sim][kernel]") {
  const auto c = coefficients(0.5, 0.5);
  const double R = 1.25e-3, m = 4.68e-5, delta = 2e-5, dt = 1e-6;
  const Vec3 n{0, 0, 1};
  Vec3 shear;
  // At rest: only the elastic force.
  HertzMindlinForce f = hertzMindlin(c, delta, n, {}, R, m, dt, shear);
  CHECK(f.elastic == Approx(hertzNormalForce(c.E_star, R, delta)));
  CHECK(f.normal == Approx(f.elastic));
  // Approaching (v_rel along -n) at 0.5 m/s: damping adds 2 sqrt(5/6) |beta| sqrt(S_n m*) 0.5.
  const double S_n = 2 * c.E_star * std::sqrt(R * delta);
  const double damping = 2 * std::sqrt(5.0 / 6.0) * -c.beta * std::sqrt(S_n * m) * 0.5;
  shear = {};
  f = hertzMindlin(c, delta, n, {0, 0, -0.5}, R, m, dt, shear);
  CHECK(f.normal == Approx(f.elastic + damping).epsilon(1e-12));
  // Separating: damping subtracts (and may make the force tensile).
  shear = {};
  f = hertzMindlin(c, delta, n, {0, 0, 0.5}, R, m, dt, shear);
  CHECK(f.normal == Approx(f.elastic - damping).epsilon(1e-12));
}

TEST_CASE("Hertz-Mindlin tangential spring: S_t = 8 G* a, Coulomb cap and rescaled spring",
          "[sim][kernel]") {
  const double R = 1.25e-3, m = 4.68e-5, delta = 2e-5, dt = 1e-6;
  const Vec3 n{0, 0, 1};
  const double a = std::sqrt(R * delta);
  SECTION("below the cap the spring is linear in the accumulated displacement") {
    const auto c = coefficients(1.0, 10.0);  // no damping, no cap in reach
    Vec3 shear;
    HertzMindlinForce f;
    for (int k = 0; k < 10; ++k) f = hertzMindlin(c, delta, n, {0.01, 0, 0}, R, m, dt, shear);
    CHECK(shear.x == Approx(10 * 0.01 * dt));
    CHECK(f.tangential.x == Approx(-8 * c.G_star * a * 10 * 0.01 * dt));
    CHECK(f.tangential.y == 0.0);
    CHECK(f.tangential.z == 0.0);
  }
  SECTION("at the cap |F_t| = mu |F_n| and the spring carries it alone") {
    const double mu = 0.3;
    const auto c = coefficients(0.5, mu);
    Vec3 shear{3e-5, -1e-5, 0};  // far beyond mu F_n / S_t
    const Vec3 v{0.2, 0.1, -0.05};
    const HertzMindlinForce f = hertzMindlin(c, delta, n, v, R, m, dt, shear);
    CHECK(norm(f.tangential) == Approx(mu * std::abs(f.normal)).epsilon(1e-12));
    const double S_t = 8 * c.G_star * a;
    const Vec3 spring_force = -S_t * shear;
    CHECK(norm(spring_force - f.tangential) < 1e-12 * norm(f.tangential));
    CHECK(std::abs(dot(f.tangential, n)) < 1e-15);
    // The force opposes the sliding (the spring had been loaded along the same direction).
    CHECK(dot(f.tangential, Vec3{0.2, 0.1, 0} + Vec3{3e-5, -1e-5, 0} * (1 / dt)) < 0);
  }
  SECTION("never exceeds the cap, for any loading") {
    const double mu = 0.45;
    const auto c = coefficients(0.3, mu);
    Vec3 shear;
    for (int k = 0; k < 200; ++k) {
      const double s = std::sin(0.1 * k), co = std::cos(0.07 * k);
      const Vec3 v{0.3 * s, 0.2 * co, 0.1 * s * co};
      const HertzMindlinForce f = hertzMindlin(c, delta * (1 + 0.5 * s), n, v, R, m, dt, shear);
      REQUIRE(norm(f.tangential) <= mu * std::abs(f.normal) * (1 + 1e-12));
    }
  }
}

TEST_CASE("the tangential spring is rotated into the new tangent plane keeping its length",
          "[sim][kernel]") {
  const auto c = coefficients(1.0, 10.0);
  const double R = 1.25e-3, m = 4.68e-5, delta = 2e-5, dt = 1e-6;
  Vec3 shear{2e-6, 1e-6, 0};  // in the plane normal to z
  const double len = norm(shear);
  // The contact normal has turned by 0.2 rad about y.
  const Vec3 n{std::sin(0.2), 0, std::cos(0.2)};
  const HertzMindlinForce f = hertzMindlin(c, delta, n, {}, R, m, dt, shear);
  CHECK(std::abs(dot(shear, n)) < 1e-18);
  CHECK(norm(shear) == Approx(len).epsilon(1e-12));
  CHECK(norm(f.tangential) == Approx(8 * c.G_star * std::sqrt(R * delta) * len).epsilon(1e-12));
}

TEST_CASE("EDEM rolling: |tau| = mu_r |F_n| R_i, a spin friction that stops but never reverses",
          "[sim][kernel]") {
  CHECK(rollingResistanceEdem(0.1, 2.0, 2e-3) == Approx(4e-4));
  CHECK(rollingResistanceEdem(0.1, -2.0, 2e-3) == Approx(4e-4));
  const double inv_I = 1e6, dt = 1e-5, torque = 4e-4;  // drop of 4e-3 rad/s per step
  Vec3 w{3e-3, -4e-3, 0};  // |w| = 5e-3
  applyRollingResistance(w, torque, inv_I, dt);
  CHECK(norm(w) == Approx(1e-3));
  CHECK(w.x / w.y == Approx(-0.75));  // direction kept
  applyRollingResistance(w, torque, inv_I, dt);
  CHECK(norm(w) == 0.0);  // stopped, not reversed
  applyRollingResistance(w, torque, inv_I, dt);
  CHECK(norm(w) == 0.0);
}

TEST_CASE("CDT rolling torque: mu_r F_n,el R* against the relative rotation", "[sim][kernel]") {
  const double mu_r = 0.2, F = 1.5, R_star = 1.25e-3;
  const Vec3 m = rollingTorqueCdt(mu_r, F, R_star, {0, 3, 4});
  CHECK(norm(m) == Approx(mu_r * F * R_star).epsilon(1e-12));
  CHECK(m.y == Approx(-0.6 * mu_r * F * R_star));
  CHECK(m.z == Approx(-0.8 * mu_r * F * R_star));
  // The magnitude does not depend on the rotation rate.
  CHECK(norm(rollingTorqueCdt(mu_r, F, R_star, {0, 1e-9, 0})) == Approx(mu_r * F * R_star));
  CHECK(norm(rollingTorqueCdt(mu_r, F, R_star, {})) == 0.0);
  // Through the evaluator: for two equal spheres R* = R/2, half the EDEM torque mu_r F R.
  InteractionCoefficients c;
  c.hertz.E_star = 5e6;
  c.hertz.G_star = 1e6;
  c.hertz.beta = 0;
  c.hertz.mu_s = 0;  // no tangential force: the torque is the rolling torque alone
  c.mu_r = mu_r;
  ContactInput in;
  in.n = {0, 0, 1};
  in.delta = 1e-5;
  in.radius_i = in.radius_j = 2.5e-3;
  in.R_star = 1.25e-3;
  in.m_star = 5e-5;
  in.omega_i = {2, 0, 0};
  Vec3 shear;
  const ContactOutput cdt = ContactEvaluator<RollingCdt>::evaluate(c, in, 1e-6, {&shear, nullptr});
  shear = {};
  const ContactOutput edem = ContactEvaluator<RollingEdem>::evaluate(c, in, 1e-6, {&shear, nullptr});
  const double F_el = hertzNormalForce(5e6, 1.25e-3, 1e-5);
  CHECK(norm(cdt.torque_i) == Approx(mu_r * F_el * 1.25e-3).epsilon(1e-12));
  CHECK(cdt.torque_i.x < 0);
  CHECK(cdt.torque_j.x > 0);
  CHECK(edem.rolling_i == Approx(mu_r * F_el * (2.5e-3 - 0.5e-5)).epsilon(1e-12));
  CHECK(norm(cdt.torque_i) / edem.rolling_i == Approx(0.5).epsilon(0.01));
}

TEST_CASE("EPSD rolling spring: k_r = 2.25 k_n mu_r^2 R*^2, limit mu_r |F_n| R*", "[sim][kernel]") {
  RollingEpsdInput in;
  in.mu_r = 0.2;
  in.damping_ratio = 0.3;
  in.normal_force = 1.5;
  in.normal_stiffness = 2e4;
  in.R_star = 1.25e-3;
  in.I_r = 1e-9;
  in.dt = 1e-5;
  const double k_r = 2.25 * in.normal_stiffness * in.mu_r * in.mu_r * in.R_star * in.R_star;
  const double m_max = in.mu_r * in.normal_force * in.R_star;
  const Vec3 n{0, 0, 1};
  SECTION("elastic: spring -k_r theta plus viscous damping") {
    Vec3 spring;
    const Vec3 w{0.5, 0, 7.0};  // the twist component (along n) is not rolling
    const Vec3 m = rollingTorqueEpsd(in, n, w, spring);
    CHECK(spring.x == Approx(-k_r * in.dt * 0.5));
    CHECK(spring.z == 0.0);
    const double c_r = in.damping_ratio * 2 * std::sqrt(in.I_r * k_r);
    CHECK(m.x == Approx(-k_r * in.dt * 0.5 - c_r * 0.5));
    CHECK(m.z == 0.0);
  }
  SECTION("fully mobilised: |M| = mu_r |F_n| R*, no damping") {
    // (The limit is on the spring torque; below it the viscous part adds to the spring.)
    Vec3 spring;
    Vec3 m;
    for (int k = 0; k < 5000; ++k) m = rollingTorqueEpsd(in, n, {0, 5.0, 0}, spring);
    CHECK(norm(spring) == Approx(m_max).epsilon(1e-12));
    CHECK(norm(m) == Approx(m_max).epsilon(1e-12));
    CHECK(m.y < 0);
    for (int k = 0; k < 1000; ++k) {
      const double s = std::sin(0.3 * k);
      m = rollingTorqueEpsd(in, n, {5 * s, 5 * std::cos(0.2 * k), 1.0}, spring);
      REQUIRE(norm(spring) <= m_max * (1 + 1e-12));
    }
  }
  SECTION("the spring follows the tangent plane keeping its length") {
    Vec3 spring{0, 1e-6, 0};  // tangent to z; the normal has turned by 0.3 rad about x
    const Vec3 n2{0, std::sin(0.3), std::cos(0.3)};
    rollingTorqueEpsd(in, n2, {}, spring);
    CHECK(std::abs(dot(spring, n2)) < 1e-20);
    CHECK(norm(spring) == Approx(1e-6).epsilon(1e-12));
  }
}
