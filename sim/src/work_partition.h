// Private to sim/: splitting the particle indices into contiguous ranges of equal cost, and the
// calling thread's range inside a parallel region (graintwin/sim/thread_split.h says why).
#pragma once

#include <omp.h>

#include <cstdint>
#include <vector>

#include "graintwin/sim/thread_split.h"

namespace graintwin::sim {

// Range bounds: part q is [bounds[q], bounds[q + 1]); parts + 1 entries, the last one n.
using RangeBounds = std::vector<std::int32_t>;

// Splits [0, n) into `parts` contiguous ranges of about equal summed cost(i) (any non-negative
// number): a range ends where the running sum first reaches its share of the total.
template <class Cost>
RangeBounds balancedRanges(std::int32_t n, int parts, Cost&& cost) {
  RangeBounds bounds(static_cast<size_t>(parts) + 1, n);
  bounds[0] = 0;
  double total = 0;
  for (std::int32_t i = 0; i < n; ++i) total += cost(i);
  double sum = 0;
  int q = 1;
  for (std::int32_t i = 0; i < n && q < parts; ++i) {
    sum += cost(i);
    while (q < parts && sum >= total * q / parts) bounds[q++] = i + 1;
  }
  return bounds;
}

// Inside a parallel region: the calling thread's particles, one contiguous range. A team of
// another size than the partition (a serial region, a runtime limit) takes whole parts, in order.
// (A range, not a visitor lambda: the loop bodies read the arrays through the captures' pointers
// otherwise, and settle10k ran 35 % slower.)
inline IndexRange threadRange(const RangeBounds& bounds) {
  const int team = omp_get_num_threads(), t = omp_get_thread_num();
  const int parts = static_cast<int>(bounds.size()) - 1;
  return {bounds[t * parts / team], bounds[(t + 1) * parts / team]};
}

// Inside a parallel region: times the calling thread's work for the split, only when the team is
// the split's (a serial region's times say nothing about the balance). A barrier's wait is not
// work: stop() before it, restart() after.
class BusyTimer {
 public:
  BusyTimer(ThreadSplit& split, int threads)
      : split_(split), on_(threads > 1 && omp_get_num_threads() == threads) {
    restart();
  }
  void restart() {
    if (on_) started_ = omp_get_wtime();
  }
  void stop() {
    if (on_) split_.addBusy(omp_get_thread_num(), omp_get_wtime() - started_);
  }

 private:
  ThreadSplit& split_;
  bool on_;
  double started_ = 0;
};

}  // namespace graintwin::sim
