#include "graintwin/compare/replicate_spread.h"

#include <array>
#include <cmath>
#include <limits>

#include "graintwin/core/error.h"

namespace graintwin::compare {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// t_0.975 for 1 .. 30 degrees of freedom.
constexpr std::array<double, 30> kT975 = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                          2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                          2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                          2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
constexpr double kNormal975 = 1.960;

}  // namespace

double studentT975(double dof) {
  if (!(dof > 0)) throw Error("Student t: degrees of freedom must be > 0", GT_CODE_LOCATION);
  if (std::isinf(dof)) return kNormal975;
  if (dof < 1) return kT975[0];  // below one dof (rounded down to none): the widest of the table
  if (dof < kT975.size() + 1) return kT975[static_cast<size_t>(std::floor(dof)) - 1];
  // Above 30: linear in 1 / dof between t(30) and the normal quantile (error < 0.001).
  return kNormal975 + (kT975.back() - kNormal975) * 30.0 / dof;
}

ReplicateSpread combinedSpread(double residual, double u_measured, double spread, size_t n) {
  if (n == 0) throw Error("replicate spread of no replicates", GT_CODE_LOCATION);
  ReplicateSpread r;
  r.replicates = n;
  r.spread = n > 1 ? spread : 0;
  r.measurement_uncertainty = u_measured;
  r.residual = residual;
  const double simulated = r.spread * r.spread * (1 + 1.0 / static_cast<double>(n));
  const double u2 = u_measured * u_measured + simulated;
  r.combined_uncertainty = std::sqrt(u2);
  r.degrees_of_freedom =
      simulated > 0 ? static_cast<double>(n - 1) * u2 * u2 / (simulated * simulated) : kInf;
  r.coverage_factor = studentT975(r.degrees_of_freedom);
  r.normalised_residual = r.combined_uncertainty > 0 ? residual / r.combined_uncertainty
                          : residual == 0            ? 0
                                                     : std::copysign(kInf, residual);
  return r;
}

ReplicateSpread replicateSpread(const std::vector<double>& values, double measured,
                                double u_measured) {
  if (values.empty()) throw Error("replicate spread of no replicates", GT_CODE_LOCATION);
  const double n = static_cast<double>(values.size());
  double sum = 0;
  for (double v : values) sum += v;
  const double mean = sum / n;
  double ss = 0;
  for (double v : values) ss += (v - mean) * (v - mean);
  const double s = values.size() > 1 ? std::sqrt(ss / (n - 1)) : 0;
  ReplicateSpread r = combinedSpread(mean - measured, u_measured, s, values.size());
  r.mean = mean;
  return r;
}

}  // namespace graintwin::compare
