// An array of small records of doubles (Vec3, Quaternion, RotationMatrix) kept as one column per
// component: entry k's x, y and z lie in three arrays, not side by side. The clump bodies are
// stored so because their kernels advance several bodies at once, one body per lane of a SIMD
// register (body_lanes.h): a component of consecutive bodies then loads as one vector instead of
// being gathered lane by lane.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace graintwin::sim {

template <class Record>
class ColumnArray {
 public:
  static constexpr int kColumns = static_cast<int>(sizeof(Record) / sizeof(double));
  static_assert(sizeof(Record) == kColumns * sizeof(double) && std::is_trivially_copyable_v<Record>,
                "a record is a plain run of doubles");
  using Components = std::array<double, kColumns>;

  size_t size() const { return columns_[0].size(); }
  bool empty() const { return columns_[0].empty(); }

  // Entry k, assembled from its columns. A const copy, so that an assignment to it (which would
  // change nothing) does not compile: entries change through set().
  const Record operator[](size_t k) const {
    Components v;
    for (int c = 0; c < kColumns; ++c) v[c] = columns_[c][k];
    return std::bit_cast<Record>(v);
  }
  void set(size_t k, const Record& record) {
    const auto v = std::bit_cast<Components>(record);
    for (int c = 0; c < kColumns; ++c) columns_[c][k] = v[c];
  }
  void push_back(const Record& record) {
    const auto v = std::bit_cast<Components>(record);
    for (int c = 0; c < kColumns; ++c) columns_[c].push_back(v[c]);
  }
  void resize(size_t n) {
    const auto v = std::bit_cast<Components>(Record{});
    for (int c = 0; c < kColumns; ++c) columns_[c].resize(n, v[c]);
  }

  // Component c of every entry, in the order of the record's members (a RotationMatrix's m[a][b]
  // is column 3a + b).
  const double* column(int c) const { return columns_[c].data(); }
  double* column(int c) { return columns_[c].data(); }
  // The column arrays themselves, for what handles every array alike (checkpoints, permutations).
  std::vector<double>& columnVector(int c) { return columns_[c]; }
  const std::vector<double>& columnVector(int c) const { return columns_[c]; }

 private:
  std::array<std::vector<double>, kColumns> columns_;
};

}  // namespace graintwin::sim
