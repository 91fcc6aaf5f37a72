#include "graintwin/calibrate/latin_hypercube.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "graintwin/calibrate/random.h"
#include "graintwin/core/error.h"

namespace graintwin::calibrate {
namespace {

// Slice indices: column j is a random permutation of 0..count-1.
Eigen::MatrixXi randomSlices(int dimension, int count, Rng& rng) {
  Eigen::MatrixXi slices(count, dimension);
  std::vector<int> order(static_cast<size_t>(count));
  for (int j = 0; j < dimension; ++j) {
    std::iota(order.begin(), order.end(), 0);
    for (int i = count - 1; i > 0; --i)
      std::swap(order[static_cast<size_t>(i)], order[rng.below(static_cast<std::uint64_t>(i) + 1)]);
    for (int i = 0; i < count; ++i) slices(i, j) = order[static_cast<size_t>(i)];
  }
  return slices;
}

// Slice centres: the maximin criterion is judged on the grid the slices define.
Eigen::MatrixXd centres(const Eigen::MatrixXi& slices) {
  return (slices.cast<double>().array() + 0.5) / static_cast<double>(slices.rows());
}

}  // namespace

double minimumDistance(const Eigen::MatrixXd& points) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index a = 0; a < points.rows(); ++a)
    for (Eigen::Index b = a + 1; b < points.rows(); ++b)
      best = std::min(best, (points.row(a) - points.row(b)).squaredNorm());
  return std::sqrt(best);
}

Eigen::MatrixXd maximinLatinHypercube(int dimension, int count, std::uint64_t seed,
                                      LatinHypercubeOptions options) {
  GT_ASSERT(dimension >= 1 && count >= 1 && options.candidates >= 1);
  Rng rng(deriveSeed(seed, 0x1A7));
  Eigen::MatrixXi best = randomSlices(dimension, count, rng);
  double bestDistance = minimumDistance(centres(best));
  for (int c = 1; c < options.candidates; ++c) {
    Eigen::MatrixXi candidate = randomSlices(dimension, count, rng);
    const double distance = minimumDistance(centres(candidate));
    if (distance > bestDistance) best = candidate, bestDistance = distance;
  }
  for (int it = 0; count > 1 && it < options.swapIterations; ++it) {
    const auto axis = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(dimension)));
    const auto a = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(count)));
    const auto b = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(count)));
    if (a == b) continue;
    std::swap(best(a, axis), best(b, axis));
    const double distance = minimumDistance(centres(best));
    if (distance > bestDistance)
      bestDistance = distance;
    else
      std::swap(best(a, axis), best(b, axis));
  }
  return centres(best);
}

}  // namespace graintwin::calibrate
