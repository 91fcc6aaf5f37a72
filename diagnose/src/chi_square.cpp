#include "graintwin/diagnose/chi_square.h"

#include <cmath>
#include <limits>

#include "graintwin/core/error.h"

namespace graintwin::diagnose {

namespace {

constexpr double kTolerance = 1e-14;
constexpr int kMaxTerms = 100000;

// P(a, x) by its series x^a e^-x / Gamma(a + 1) sum_n x^n / ((a + 1) ... (a + n)).
double lowerSeries(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < kMaxTerms; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kTolerance) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) by the continued fraction 1 / (x + 1 - a - 1 (1 - a) / (x + 3 - a - ...)), evaluated
// with the modified Lentz method.
double upperFraction(double a, double x) {
  const double tiny = std::numeric_limits<double>::min() / kTolerance;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int n = 1; n < kMaxTerms; ++n) {
    const double an = -n * (n - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1) < kTolerance) break;
  }
  return h * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

}  // namespace

double upperIncompleteGammaRatio(double a, double x) {
  GT_ASSERT(a > 0 && x >= 0);
  if (x == 0) return 1;
  if (x < a + 1) return 1 - lowerSeries(a, x);
  return upperFraction(a, x);
}

double chiSquareSurvival(double x, double dof) {
  GT_ASSERT(dof > 0);
  if (!(x > 0)) return 1;
  return upperIncompleteGammaRatio(dof / 2, x / 2);
}

}  // namespace graintwin::diagnose
