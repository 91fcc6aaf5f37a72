// A maximin Latin hypercube: `count` points in [0, 1)^d at the centres of the cells, exactly one
// in each of the `count` equal slices of every axis, chosen among random Latin hypercubes (and
// improved by swapping two points' coordinates in one axis) to make the smallest distance between
// two points as large as possible (Morris and Mitchell 1995). The same for the same seed.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace graintwin::calibrate {

struct LatinHypercubeOptions {
  int candidates = 20;        // random Latin hypercubes drawn; the best one is improved
  int swapIterations = 2000;  // coordinate swaps tried on it (kept when the maximin improves)
};

Eigen::MatrixXd maximinLatinHypercube(int dimension, int count, std::uint64_t seed,
                                      LatinHypercubeOptions options = {});

// The smallest Euclidean distance between two rows of `points` (infinity for fewer than 2).
double minimumDistance(const Eigen::MatrixXd& points);

}  // namespace graintwin::calibrate
