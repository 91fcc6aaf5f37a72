// Private to sim/: reorders one structure-of-arrays field by a permutation. The particles'
// arrays are reordered by cell at every list build, the clump bodies' by their first members.
#pragma once

#include <cstdint>
#include <vector>

namespace graintwin::sim {

// New index k of `a` holds what index new_to_old[k] held, on `threads`; `scratch` is reused
// between calls of one element type (it ends holding the old contents). A shorter new_to_old
// (indices left out: deleted particles) shrinks `a` to its length.
template <class T>
void permuteArray(std::vector<T>& a, const std::vector<std::int32_t>& new_to_old, int threads,
                  std::vector<T>& scratch) {
  scratch.resize(new_to_old.size());
  const auto n = static_cast<std::int64_t>(new_to_old.size());
#pragma omp parallel for num_threads(threads) schedule(static) if (n >= 4096)
  for (std::int64_t k = 0; k < n; ++k) scratch[k] = a[new_to_old[k]];
  a.swap(scratch);
}

template <class T>
void permuteArray(std::vector<T>& a, const std::vector<std::int32_t>& new_to_old, int threads) {
  std::vector<T> scratch;
  permuteArray(a, new_to_old, threads, scratch);
}

}  // namespace graintwin::sim
