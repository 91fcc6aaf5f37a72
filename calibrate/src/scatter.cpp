#include "graintwin/calibrate/scatter.h"

#include <cmath>
#include <numeric>

namespace graintwin::calibrate {

ScatterEstimate pooledScatter(const std::vector<std::vector<double>>& groups) {
  double sumOfSquares = 0.0;
  ScatterEstimate estimate;
  for (const std::vector<double>& g : groups) {
    if (g.size() < 2) continue;
    const double mean = std::accumulate(g.begin(), g.end(), 0.0) / static_cast<double>(g.size());
    for (double y : g) sumOfSquares += (y - mean) * (y - mean);
    estimate.degreesOfFreedom += static_cast<int>(g.size()) - 1;
  }
  if (estimate.degreesOfFreedom > 0)
    estimate.sd = std::sqrt(sumOfSquares / estimate.degreesOfFreedom);
  return estimate;
}

}  // namespace graintwin::calibrate
