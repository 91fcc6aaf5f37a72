#include "graintwin/calibrate/expected_improvement.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graintwin::calibrate {

double standardNormalCdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

double standardNormalPdf(double z) {
  return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
}

double expectedImprovement(double mean, double sd, double best) {
  if (!(sd > 0.0)) return std::max(best - mean, 0.0);
  const double z = (best - mean) / sd;
  return std::max(0.0, (best - mean) * standardNormalCdf(z) + sd * standardNormalPdf(z));
}

double expectedImprovementLogNormal(double mean, double sd, double best, double shift) {
  const double k = best + shift;
  if (!(k > 0.0)) return 0.0;
  if (!(sd > 0.0)) return std::max(k - std::exp(mean), 0.0);
  const double z = (std::log(k) - mean) / sd;
  const double value =
      k * standardNormalCdf(z) - std::exp(mean + 0.5 * sd * sd) * standardNormalCdf(z - sd);
  return std::max(0.0, value);
}

}  // namespace graintwin::calibrate
