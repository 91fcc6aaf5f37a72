#include "graintwin/sim/contact/limited_damping.h"

#include <algorithm>
#include <cmath>

#include "graintwin/core/error.h"

namespace graintwin::sim {

namespace {

// Dimensionless time step of the integration (the contact lasts ~3.2, elastic, or less), reached
// from kFirstStep by doubling: the damping's x^0.25 is singular at the first touch, where a
// fixed step would cost the result its fourth order (an error of 2e-6 at this step instead of
// 1e-8, against a step of 1e-5).
constexpr double kStep = 5e-4;
constexpr double kFirstStep = 1e-9;

// Dimensionless acceleration of the limited law at overlap x and overlap rate v.
double limitedAcceleration(double x, double v, double damping) {
  const double xp = std::max(x, 0.0);
  const double quarter = std::sqrt(std::sqrt(xp));
  return -std::max(xp * std::sqrt(xp) + damping * quarter * v, 0.0);
}

}  // namespace

double limitedHertzRestitution(double beta) {
  const double damping = std::sqrt(5.0) * std::abs(beta);
  double x = 0, v = 1, h = kFirstStep;
  // Classic Runge-Kutta until the surfaces part (x < 0 after the compression). Past the force's
  // zero the motion is uniform (x^1.25 falls, |x'| stays), so the rebound speed is final there.
  for (int step = 0; step < 1000000; ++step, h = std::min(2 * h, kStep)) {
    const double k1x = v, k1v = limitedAcceleration(x, v, damping);
    const double k2x = v + 0.5 * h * k1v;
    const double k2v = limitedAcceleration(x + 0.5 * h * k1x, k2x, damping);
    const double k3x = v + 0.5 * h * k2v;
    const double k3v = limitedAcceleration(x + 0.5 * h * k2x, k3x, damping);
    const double k4x = v + h * k3v;
    const double k4v = limitedAcceleration(x + h * k3x, k4x, damping);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (v < 0 && (x <= 0 || limitedAcceleration(x, v, damping) == 0)) return -v;
  }
  GT_ASSERT(false);  // the contact always ends: the compression is bounded, the return too
  return 0;
}

double limitedDampingRatio(double restitution) {
  GT_ASSERT(restitution > 0 && restitution <= 1);
  if (restitution == 1) return 0;
  // The restitution falls monotonically with |beta|: bracket it, then bisect.
  double lo = 0, hi = 1;
  while (limitedHertzRestitution(-hi) > restitution) {
    lo = hi;
    hi *= 2;
    GT_ASSERT(hi < 1e9);  // restitution > 0 is reached at a finite damping
  }
  for (int k = 0; k < 60 && hi - lo > 1e-12 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (limitedHertzRestitution(-mid) > restitution ? lo : hi) = mid;
  }
  return -0.5 * (lo + hi);
}

}  // namespace graintwin::sim
