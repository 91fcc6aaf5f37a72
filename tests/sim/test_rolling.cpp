// Rolling resistance: EDEM deceleration of a sphere rolling on a plane against the analytic
// rate, EPSD bringing it to rest, and LIGGGHTS cdt giving half the EDEM torque for two equal
// spheres.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "sim_test_util.h"

using namespace gt_test;

namespace {

constexpr double kR = 2.5e-3;   // m
constexpr double kG = 9.81;     // m/s^2
constexpr double kMuR = 0.1;
constexpr double kV0 = 0.1;     // m/s, initial rolling speed

// Static Hertz overlap under a load F: delta = (3 F / (4 E* sqrt(R*)))^(2/3).
double staticOverlap(double F, double E_star, double R_star) {
  return std::pow(3 * F / (4 * E_star * std::sqrt(R_star)), 2.0 / 3.0);
}

struct RollingRun {
  std::vector<double> t, v, w;  // time [s], v_x [m/s], omega_y [rad/s]
  std::vector<double> x;        // m, centre position along x
  double delta = 0;             // m, static overlap
};

// A sphere rolling without slipping along +x on a floor, from rest in the normal direction.
RollingRun rollOnFloor(RollingModelKind model, double duration) {
  const MaterialDef m = softMaterial();
  const double E_star = 1 / (2 * (1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);
  const double mass = sphereMass(m.density, kR);
  RollingRun run;
  run.delta = staticOverlap(mass * kG, E_star, kR);
  SimulationDef d = baseDef(1e-5);
  d.gravity = {0, 0, -kG};
  d.rolling_model = model;
  d.materials = {m};
  d.interactions = {interaction("soft", "soft", 0.5, kMuR, 0.5)};
  // Rolling without slipping: the contact point (-R z) is at rest, v = omega_y R.
  d.spheres = {sphere("soft", {0, 0, kR - run.delta}, kR, {kV0, 0, 0}, {0, kV0 / kR, 0})};
  d.walls = {plane("floor", "soft", {0, 0, 0}, {0, 0, 1})};
  Simulation s(d);
  const long steps = static_cast<long>(duration / d.dt);
  for (long k = 0; k < steps; ++k) {
    s.step();
    if (k % 10 == 0) {
      const auto& p = s.particles();
      run.t.push_back(s.time());
      run.v.push_back(p.velocity[0].x);
      run.w.push_back(p.omega[0].y);
      run.x.push_back(p.position[0].x);
    }
  }
  return run;
}

// First sample at which v has fallen to `fraction` of v0.
size_t firstBelow(const RollingRun& r, double v) {
  for (size_t k = 0; k < r.v.size(); ++k)
    if (r.v[k] <= v) return k;
  return r.v.size();
}

}  // namespace

TEST_CASE("EDEM rolling friction: a rolling sphere decelerates at 5/7 mu_r g and stops",
          "[sim][verify][rolling]") {
  // Derivation. Rolling on a floor along +x with spin omega_y = v / R (no slip); the floor's
  // friction force F_x acts at the contact point -R z, the EDEM torque M = mu_r m g R_arm
  // opposes the spin (R_arm = R - delta/2, the centre-to-contact-point distance):
  //   m dv/dt = F_x,   I d(omega_y)/dt = -R F_x - M,   dv/dt = R d(omega_y)/dt
  //   =>  dv/dt (I/R + m R) = -M  =>  a = M / (R (m + I/R^2)) = 5/7 mu_r g R_arm / R
  // with I = 2/5 m R^2. R_arm/R = 1 - 7e-4 here, so a = (5/7) mu_r g to 0.07 %.
  const RollingRun r = rollOnFloor(RollingModelKind::edem, 0.25);
  const double a_expected = 5.0 / 7.0 * kMuR * kG * (kR - 0.5 * r.delta) / kR;
  const double t_stop_expected = kV0 / a_expected;
  // Line fit of v(t) over the middle of the motion: between 80 % and 20 % of v0.
  const size_t k0 = firstBelow(r, 0.8 * kV0), k1 = firstBelow(r, 0.2 * kV0);
  REQUIRE(k1 < r.v.size());
  REQUIRE(k1 > k0 + 100);
  const LineFit fit = fitLine({r.t.begin() + k0, r.t.begin() + k1}, {r.v.begin() + k0, r.v.begin() + k1});
  INFO("deceleration measured " << -fit.slope << " m/s^2, analytic " << a_expected << " m/s^2");
  CHECK(relErr(-fit.slope, a_expected) < 0.02);
  // Rolling without slipping throughout the fit window.
  for (size_t k = k0; k < k1; k += 50) CHECK(r.w[k] * kR == Approx(r.v[k]).epsilon(0.01));
  // It comes to rest near the analytic stopping time: the spin limiter stops the spin, which
  // then stays exactly zero (never reverses).
  const size_t k_stop = firstBelow(r, 1e-4 * kV0);
  REQUIRE(k_stop < r.v.size());
  INFO("stopped at " << r.t[k_stop] << " s, analytic " << t_stop_expected << " s");
  CHECK(relErr(r.t[k_stop], t_stop_expected) < 0.03);
  double v_after = 0, w_after = 0, x_range = 0, v_tail = 0;
  const double x_stop = r.x[k_stop];
  const size_t k_tail = k_stop + static_cast<size_t>(0.05 / (r.t[1] - r.t[0]));
  REQUIRE(k_tail < r.v.size());
  for (size_t k = k_stop; k < r.v.size(); ++k) {
    v_after = std::max(v_after, std::abs(r.v[k]));
    w_after = std::max(w_after, std::abs(r.w[k]));
    x_range = std::max(x_range, std::abs(r.x[k] - x_stop));
    if (k >= k_tail) v_tail = std::max(v_tail, std::abs(r.v[k]));
  }
  // When the spin stops, the tangential spring still holds the friction force that decelerated
  // the sphere, F = m a; released, it makes the centre recoil by at most F / S_t with a speed of
  // at most F / sqrt(S_t m) (spring energy F^2 / (2 S_t)), S_t = 8 G* sqrt(R delta), and the
  // tangential damping kills it within a few periods (2 pi sqrt(m / S_t) = 2.5 ms).
  const MaterialDef m = softMaterial();
  const double G_star = 1 / (4 * (2 - m.poisson_ratio) * (1 + m.poisson_ratio) / m.youngs_modulus);
  const double S_t = 8 * G_star * std::sqrt(kR * r.delta);
  const double mass = sphereMass(m.density, kR);
  const double F = mass * a_expected;
  INFO("after stopping: max |v| " << v_after << " m/s (spring recoil bound " << F / std::sqrt(S_t * mass)
                                  << "), max |omega| " << w_after << " rad/s, drift " << x_range
                                  << " m (bound " << F / S_t << "), max |v| 50 ms later " << v_tail);
  CHECK(w_after == 0.0);
  CHECK(*std::min_element(r.w.begin(), r.w.end()) >= 0.0);
  CHECK(v_after < 1.05 * F / std::sqrt(S_t * mass));
  CHECK(x_range < 2.1 * F / S_t);
  CHECK(v_tail < 1e-6 * kV0);
  GT_REPORT("EDEM rolling: deceleration " << -fit.slope << " m/s^2 vs analytic " << a_expected
                                          << "; stop at " << r.t[k_stop] << " s vs " << t_stop_expected
                                          << " s; after stop max |omega| " << w_after << ", recoil |v| "
                                          << v_after << " m/s (bound " << F / std::sqrt(S_t * mass)
                                          << "), |v| 50 ms later " << v_tail);
}

TEST_CASE("EPSD rolling resistance brings a rolling sphere to rest", "[sim][verify][rolling]") {
  const RollingRun r = rollOnFloor(RollingModelKind::epsd, 0.4);
  // Fully mobilised while it rolls, the EPSD torque is mu_r |F_n| R* (R* = R at a wall): the
  // same constant-torque deceleration 5/7 mu_r g, so it stops after about v0 / a.
  const double a_expected = 5.0 / 7.0 * kMuR * kG;
  const size_t k0 = firstBelow(r, 0.8 * kV0), k1 = firstBelow(r, 0.2 * kV0);
  REQUIRE(k1 < r.v.size());
  const LineFit fit = fitLine({r.t.begin() + k0, r.t.begin() + k1}, {r.v.begin() + k0, r.v.begin() + k1});
  INFO("EPSD deceleration " << -fit.slope << " m/s^2, constant-torque value " << a_expected);
  CHECK(relErr(-fit.slope, a_expected) < 0.02);
  // At rest over the last 0.1 s: speed, spin and position settled.
  const size_t tail = r.v.size() - r.v.size() / 4;
  double v_max = 0, w_max = 0, x_range = 0;
  for (size_t k = tail; k < r.v.size(); ++k) {
    v_max = std::max(v_max, std::abs(r.v[k]));
    w_max = std::max(w_max, std::abs(r.w[k]));
    x_range = std::max(x_range, std::abs(r.x[k] - r.x[tail]));
  }
  INFO("last 0.1 s: max |v| " << v_max << " m/s, max |omega| " << w_max << " rad/s, drift " << x_range << " m");
  GT_REPORT("EPSD rolling: deceleration " << -fit.slope << " m/s^2 vs " << a_expected << "; last 0.1 s max |v| "
                                          << v_max << " m/s, max |omega| " << w_max << " rad/s, drift " << x_range << " m");
  CHECK(v_max < 1e-4 * kV0);
  CHECK(w_max * kR < 1e-4 * kV0);
  CHECK(x_range < 1e-6);
}

namespace {

// Torque on a sphere spinning about a horizontal axis on top of an equal frozen sphere,
// pressed by its weight (F_n = m g), with mu_s = 0 so that no tangential force acts: the
// only torque is the rolling torque, measured as I times the angular deceleration.
double rollingTorqueOnSphere(RollingModelKind model, double& normal_force, double& arm) {
  const MaterialDef m = softMaterial();
  const double E_star = 1 / (2 * (1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus);
  const double mass = sphereMass(m.density, kR);
  normal_force = mass * kG;
  const double delta = staticOverlap(normal_force, E_star, 0.5 * kR);
  arm = kR - 0.5 * delta;
  SimulationDef d = baseDef(1e-5);
  d.gravity = {0, 0, -kG};
  d.rolling_model = model;
  d.materials = {m};
  d.interactions = {interaction("soft", "soft", 0.0, kMuR, 0.5)};
  const double w0 = 10;  // rad/s about x
  d.spheres = {sphere("soft", {0, 0, 0}, kR, {}, {}, true),
               sphere("soft", {0, 0, 2 * kR - delta}, kR, {}, {w0, 0, 0})};
  Simulation s(d);
  std::vector<double> t, w;
  for (int k = 0; k < 4000; ++k) {
    s.step();
    const double wx = s.particles().omega[indexOf(s, 1)].x;
    if (wx < 0.2 * w0) break;
    if (wx < 0.9 * w0) {
      t.push_back(s.time());
      w.push_back(wx);
    }
  }
  REQUIRE(t.size() > 100);
  const double inertia = 0.4 * mass * kR * kR;
  return -fitLine(t, w).slope * inertia;
}

}  // namespace

TEST_CASE("LIGGGHTS cdt gives half the EDEM rolling torque for two equal spheres",
          "[sim][verify][rolling]") {
  double F = 0, arm = 0;
  const double m_edem = rollingTorqueOnSphere(RollingModelKind::edem, F, arm);
  const double m_cdt = rollingTorqueOnSphere(RollingModelKind::cdt, F, arm);
  // EDEM: mu_r |F_n| R_arm, R_arm = R - delta/2; cdt: mu_r |F_n,el| R*, R* = R/2.
  INFO("EDEM torque " << m_edem << " N m (analytic " << kMuR * F * arm << "), cdt " << m_cdt
                      << " N m (analytic " << kMuR * F * 0.5 * kR << "), ratio " << m_cdt / m_edem);
  GT_REPORT("rolling torque two equal spheres: EDEM " << m_edem << " N m vs " << kMuR * F * arm << ", cdt " << m_cdt
                                                       << " vs " << kMuR * F * 0.5 * kR << ", ratio cdt/EDEM "
                                                       << m_cdt / m_edem << " vs 0.5");
  CHECK(relErr(m_edem, kMuR * F * arm) < 0.02);
  CHECK(relErr(m_cdt, kMuR * F * 0.5 * kR) < 0.02);
  CHECK(relErr(m_cdt / m_edem, 0.5) < 0.02);
}
