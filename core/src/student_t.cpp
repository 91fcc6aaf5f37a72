#include "graintwin/core/student_t.h"

#include <cmath>

#include "graintwin/core/error.h"

namespace graintwin::stats {
namespace {

// The continued fraction of the regularized incomplete beta function I_x(a, b), evaluated by
// the modified Lentz method; converges quickly for x < (a + 1) / (a + b + 2).
double betaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEps = 1e-15;
  double c = 1;
  double d = 1 - (a + b) * x / (a + 1);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1 / d;
  double f = d;
  for (int m = 1; m <= 500; ++m) {
    const double two_m = 2.0 * m;
    // The even and the odd step of the fraction's terms d_{2m}, d_{2m+1}.
    for (const double term : {m * (b - m) * x / ((a + two_m - 1) * (a + two_m)),
                              -(a + m) * (a + b + m) * x / ((a + two_m) * (a + two_m + 1))}) {
      d = 1 + term * d;
      if (std::abs(d) < kTiny) d = kTiny;
      c = 1 + term / c;
      if (std::abs(c) < kTiny) c = kTiny;
      d = 1 / d;
      f *= c * d;
      if (term == 0) return f;
    }
    if (std::abs(c * d - 1) < kEps) break;
  }
  return f;
}

// I_x(a, b), x in [0, 1].
double regularizedBeta(double x, double a, double b) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1) / (a + b + 2)) return front * betaContinuedFraction(a, b, x) / a;
  return 1 - front * betaContinuedFraction(b, a, 1 - x) / b;  // the symmetry I_x = 1 - I_1-x
}

}  // namespace

double studentTCdf(double t, double dof) {
  if (!(dof > 0)) throw Error("Student t: degrees of freedom must be > 0", GT_CODE_LOCATION);
  if (std::isinf(dof)) return 0.5 * std::erfc(-t / std::sqrt(2.0));
  const double tail = 0.5 * regularizedBeta(dof / (dof + t * t), dof / 2, 0.5);  // P(T > |t|)
  return t >= 0 ? 1 - tail : tail;
}

double studentTQuantile(double p, double dof) {
  if (!(p > 0 && p < 1))
    throw Error("Student t quantile: the probability must lie in (0, 1)", GT_CODE_LOCATION);
  if (p < 0.5) return -studentTQuantile(1 - p, dof);
  // Bracket, then bisect: the CDF is monotone, and 200 halvings reach any double's precision.
  double lo = 0, hi = 1;
  while (studentTCdf(hi, dof) < p) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace graintwin::stats
