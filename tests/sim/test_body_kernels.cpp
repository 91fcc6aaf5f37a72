// The clump drift and finish at every lane width this build and processor offer
// (sim/src/body_kernels.h): the same bits as one body at a time, tails, large turns (the exact
// sine) and unequal moments included, so the width the program picks changes its speed and
// nothing else; and the finish against the formulas.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>
#include <vector>

#include "body_kernels.h"
#include "graintwin/sim/clump_bodies.h"

using graintwin::Vec3;
using graintwin::sim::ClumpBodies;
using graintwin::sim::Quaternion;

namespace {

// Bodies of random state. Those in [24, 32) and body 41 spin fast enough that a sub-rotation
// turns them by more than the series' range (the exact sine, and a lane group checked lane by
// lane), the others slowly (the series alone); every seventh has no spin resistance, every third
// one large enough to stop its spin within the step (the limiter's other branch).
ClumpBodies randomBodies(int n, double dt) {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double scale) { return Vec3{scale * u(rng), scale * u(rng), scale * u(rng)}; };
  ClumpBodies B;
  for (int k = 0; k < n; ++k) {
    const Quaternion q = Quaternion{u(rng), u(rng), u(rng), u(rng)}.normalized();
    // Principal moments of a few-millimetre clump of 1430 kg/m^3 [kg m^2], all unequal.
    const Vec3 inertia{1e-10 * (1.5 + u(rng)), 2.5e-10 * (1.5 + u(rng)), 4e-10 * (1.5 + u(rng))};
    const bool fast = (k >= 24 && k < 32) || k == 41;
    const double spin_rate = fast ? 0.05 / dt : 50.0;  // rad/s: 0.05 rad per step, or slow
    const Vec3 lb{inertia.x * spin_rate * u(rng), inertia.y * spin_rate * u(rng),
                  inertia.z * spin_rate * u(rng)};
    const double mass = 1e-7 * (1.5 + u(rng));
    B.position.push_back(vec(0.05));
    B.velocity.push_back(vec(1.0));
    B.velocity_half.push_back(vec(1.0));
    B.orientation.push_back(q);
    B.angular_momentum.push_back(lb);
    B.angular_momentum_half.push_back(lb);
    B.omega.push_back(vec(spin_rate));
    B.force.push_back(vec(1e-3));
    B.torque.push_back(vec(1e-6));
    B.torque_body.push_back(vec(1e-6));
    B.spin_resistance.push_back(k % 7 == 0 ? 0.0 : k % 3 == 1 ? 1e-2 : 1e-7 * (1 + u(rng)));
    B.rotation.push_back(graintwin::sim::RotationMatrix(q));
    B.inv_inertia.push_back({1 / inertia.x, 1 / inertia.y, 1 / inertia.z});
    B.mass.push_back(mass);
    B.inv_mass.push_back(1 / mass);
    B.shape.push_back(0);
    B.id.push_back(k);
  }
  return B;
}

template <class T>
bool sameBits(const graintwin::sim::ColumnArray<T>& a, const graintwin::sim::ColumnArray<T>& b) {
  if (a.size() != b.size()) return false;
  for (int c = 0; c < graintwin::sim::ColumnArray<T>::kColumns; ++c)
    if (std::memcmp(a.column(c), b.column(c), a.size() * sizeof(double)) != 0) return false;
  return true;
}

}  // namespace

TEST_CASE("the clump drift gives the same bits at every lane width", "[sim][clump][lanes]") {
  const double dt = 1e-5;
  const int n = 47;  // lane groups, the build's pack for the rest, and a lone body
  const ClumpBodies start = randomBodies(n, dt);
  ClumpBodies one = start;
  graintwin::sim::driftBodies(one, 0, n, dt, 1);
  const std::vector<int> widths = graintwin::sim::availableBodyLaneWidths();
  REQUIRE(widths.size() >= 2);
  if (widths.back() < 8) WARN("this processor runs lane widths up to " << widths.back() << " only");
  CHECK(graintwin::sim::bodyLaneWidth() == widths.back());
  for (int width : widths) {
    INFO("lane width " << width);
    ClumpBodies lanes = start;
    // In two runs, the second starting mid-way (as a thread's chunk does), at an odd body: its
    // lane groups start at addresses aligned for one double only.
    graintwin::sim::driftBodies(lanes, 0, 13, dt, width);
    graintwin::sim::driftBodies(lanes, 13, n, dt, width);
    CHECK(sameBits(lanes.position, one.position));
    CHECK(sameBits(lanes.velocity, one.velocity));
    CHECK(sameBits(lanes.velocity_half, one.velocity_half));
    CHECK(sameBits(lanes.orientation, one.orientation));
    CHECK(sameBits(lanes.angular_momentum_half, one.angular_momentum_half));
    CHECK(sameBits(lanes.omega, one.omega));
    CHECK(sameBits(lanes.rotation, one.rotation));
  }
  // Not vacuous: the drift moved every body and turned every one whose spin was not stopped, and
  // some spins were stopped outright (the limiter's whole-spin branch: the half step's limit
  // dt/2 * T_r beyond the momentum along the spin, |l.w| / |w| with w = l / I).
  int stopped = 0;
  for (int k = 0; k < n; ++k) {
    CHECK(!(one.position[k] == start.position[k]));
    const Vec3 l = start.angular_momentum[k] + 0.5 * dt * start.torque_body[k];
    const Vec3 inv = start.inv_inertia[k];
    const Vec3 w{l.x * inv.x, l.y * inv.y, l.z * inv.z};
    const double limit = 0.5 * dt * start.spin_resistance[k];
    const bool stops = limit > 0 && limit * limit * dot(w, w) >= dot(l, w) * dot(l, w);
    stopped += stops ? 1 : 0;
    if (!stops) CHECK(!(one.orientation[k].w == start.orientation[k].w));
  }
  CHECK(stopped >= 5);
}

TEST_CASE("the clump finish gives the same bits at every lane width", "[sim][clump][lanes]") {
  const double dt = 1e-5;
  const int n = 47;
  ClumpBodies start = randomBodies(n, dt);
  graintwin::sim::driftBodies(start, 0, n, dt, 1);
  for (int k = 0; k < n; ++k) {  // and the new forces of a force pass
    start.force.set(k, -2.0 * start.force[k]);
    start.torque.set(k, -2.0 * start.torque[k]);
  }
  for (bool kick : {true, false}) {
    INFO((kick ? "with" : "without") << " the kick");
    ClumpBodies one = start;
    graintwin::sim::finishBodies(one, 0, n, dt, kick, 1);
    for (int width : graintwin::sim::availableBodyLaneWidths()) {
      INFO("lane width " << width);
      ClumpBodies lanes = start;
      graintwin::sim::finishBodies(lanes, 0, 13, dt, kick, width);
      graintwin::sim::finishBodies(lanes, 13, n, dt, kick, width);
      CHECK(sameBits(lanes.torque_body, one.torque_body));
      CHECK(sameBits(lanes.velocity, one.velocity));
      CHECK(sameBits(lanes.angular_momentum, one.angular_momentum));
      CHECK(sameBits(lanes.omega, one.omega));
    }
    // Against the formulas: the torque in the body frame, R^T T; with the kick, the velocity
    // v_half + dt/2 F/m and (where no spin resistance acts) the momentum l_half + dt/2 T_body;
    // without it, velocity and spin as the drift left them.
    auto near = [](const Vec3& a, const Vec3& b) { return norm(a - b) <= 1e-12 * norm(b); };
    for (int k = 0; k < n; ++k) {
      const graintwin::sim::RotationMatrix R = start.rotation[k];
      const Vec3 t_body = R.rotateInverse(start.torque[k]);
      CHECK(near(one.torque_body[k], t_body));
      if (!kick) {
        CHECK(one.velocity[k] == start.velocity[k]);
        CHECK(one.omega[k] == start.omega[k]);
        continue;
      }
      CHECK(near(one.velocity[k],
                 start.velocity_half[k] + 0.5 * dt * start.inv_mass[k] * start.force[k]));
      if (start.spin_resistance[k] == 0)
        CHECK(near(one.angular_momentum[k], start.angular_momentum_half[k] + 0.5 * dt * t_body));
    }
  }
}
