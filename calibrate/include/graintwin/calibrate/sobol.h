// Sobol' low-discrepancy points in up to 16 dimensions, optionally scrambled.
//
// Direction numbers: the first dimension is van der Corput's; dimensions 2-16 use the primitive
// polynomials and initial direction numbers m_k of S. Joe and F. Y. Kuo, "Constructing Sobol
// sequences with better two-dimensional projections", SIAM J. Sci. Comput. 30 (2008) 2635-2654,
// table new-joe-kuo-6.21201 (its first 15 rows). 32-bit digits.
//
// Scrambling (a seed given): Matousek's random linear matrix scramble (a random lower-triangular
// binary matrix with unit diagonal per dimension, applied to the digits) followed by a random
// digital shift. Both keep the (t, m, s)-net property: every block of 2^m points starting at a
// multiple of 2^m still puts the right count in each elementary interval, while the points lose
// the unscrambled sequence's alignment on the grid and its point at the origin.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

namespace graintwin::calibrate {

class SobolSequence {
 public:
  static constexpr int maxDimension = 16;
  static constexpr int bits = 32;

  // Throws graintwin::Error unless 1 <= dimension <= maxDimension.
  explicit SobolSequence(int dimension, std::optional<std::uint64_t> scrambleSeed = {});

  int dimension() const { return dimension_; }
  // The index-th point (natural order, index 0 first) in [0, 1)^d.
  Eigen::VectorXd point(std::uint32_t index) const;
  // Points first .. first + count - 1 as the rows of a count x d matrix.
  Eigen::MatrixXd points(std::uint32_t first, int count) const;

 private:
  int dimension_;
  std::array<std::array<std::uint32_t, bits>, maxDimension> directions_{};
  std::array<std::uint32_t, maxDimension> shift_{};
};

// `count` scrambled Sobol' points (rows) in [0, 1)^dimension, the same for the same seed.
Eigen::MatrixXd sobolDesign(int dimension, int count, std::uint64_t seed);

}  // namespace graintwin::calibrate
