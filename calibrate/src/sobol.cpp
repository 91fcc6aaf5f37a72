#include "graintwin/calibrate/sobol.h"

#include <bit>

#include "graintwin/calibrate/random.h"
#include "graintwin/core/error.h"

namespace graintwin::calibrate {
namespace {

// One row of Joe and Kuo's table: degree s, polynomial coefficients a, initial m_1 .. m_s.
struct DirectionRow {
  int degree;
  std::uint32_t coefficients;
  std::array<std::uint32_t, 6> initial;
};

// new-joe-kuo-6.21201, dimensions 2-16.
constexpr std::array<DirectionRow, SobolSequence::maxDimension - 1> kJoeKuo{{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
}};

using Directions = std::array<std::uint32_t, SobolSequence::bits>;

Directions vanDerCorputDirections() {
  Directions v{};
  for (int k = 0; k < SobolSequence::bits; ++k) v[k] = 1u << (31 - k);
  return v;
}

// Bratley-Fox recurrence: v_k = v_{k-s} ^ (v_{k-s} >> s) ^ sum_l a_l v_{k-l}.
Directions recurrenceDirections(const DirectionRow& row) {
  const int s = row.degree;
  Directions v{};
  for (int k = 0; k < s; ++k) v[k] = row.initial[k] << (31 - k);
  for (int k = s; k < SobolSequence::bits; ++k) {
    v[k] = v[k - s] ^ (v[k - s] >> s);
    for (int l = 1; l < s; ++l)
      if ((row.coefficients >> (s - 1 - l)) & 1u) v[k] ^= v[k - l];
  }
  return v;
}

// Lower-triangular binary matrix with unit diagonal, one row mask per output digit (digit r is
// bit 31 - r): output digit r depends on input digits 0..r.
std::array<std::uint32_t, SobolSequence::bits> randomLowerTriangular(Rng& rng) {
  std::array<std::uint32_t, SobolSequence::bits> rows{};
  for (int r = 0; r < SobolSequence::bits; ++r) {
    const std::uint32_t diagonal = 1u << (31 - r);
    const std::uint32_t above = r == 0 ? 0u : ~((diagonal << 1) - 1u);  // digits 0..r-1
    rows[r] = diagonal | (static_cast<std::uint32_t>(rng.next()) & above);
  }
  return rows;
}

std::uint32_t multiply(const std::array<std::uint32_t, SobolSequence::bits>& rows,
                       std::uint32_t digits) {
  std::uint32_t out = 0;
  for (int r = 0; r < SobolSequence::bits; ++r)
    if (std::popcount(rows[r] & digits) & 1) out |= 1u << (31 - r);
  return out;
}

}  // namespace

SobolSequence::SobolSequence(int dimension, std::optional<std::uint64_t> scrambleSeed)
    : dimension_(dimension) {
  GT_ASSERT(dimension >= 1 && dimension <= maxDimension);
  for (int j = 0; j < dimension; ++j)
    directions_[j] = j == 0 ? vanDerCorputDirections() : recurrenceDirections(kJoeKuo[j - 1]);
  if (!scrambleSeed) return;
  Rng rng(*scrambleSeed);
  for (int j = 0; j < dimension; ++j) {
    const auto matrix = randomLowerTriangular(rng);
    for (auto& v : directions_[j]) v = multiply(matrix, v);
    shift_[j] = static_cast<std::uint32_t>(rng.next() >> 32);
  }
}

Eigen::VectorXd SobolSequence::point(std::uint32_t index) const {
  Eigen::VectorXd x(dimension_);
  for (int j = 0; j < dimension_; ++j) {
    std::uint32_t digits = shift_[j];
    for (int k = 0; k < bits; ++k)
      if ((index >> k) & 1u) digits ^= directions_[j][k];
    x[j] = static_cast<double>(digits) * 0x1.0p-32;
  }
  return x;
}

Eigen::MatrixXd SobolSequence::points(std::uint32_t first, int count) const {
  Eigen::MatrixXd rows(count, dimension_);
  for (int i = 0; i < count; ++i) rows.row(i) = point(first + static_cast<std::uint32_t>(i));
  return rows;
}

Eigen::MatrixXd sobolDesign(int dimension, int count, std::uint64_t seed) {
  return SobolSequence(dimension, deriveSeed(seed, 0x5000)).points(0, count);
}

}  // namespace graintwin::calibrate
