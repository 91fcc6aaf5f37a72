// Private to sim/: splitting the particle indices into contiguous ranges of equal cost, and
// handing their chunks to the threads of a parallel region (graintwin/sim/thread_split.h says
// why ranges).
#pragma once

#include <omp.h>

#include <algorithm>
#include <atomic>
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

// Chunks of the parts of a partition, handed out inside a parallel region: each thread takes the
// chunks of its own part first, in order (its particles' data is in its core's cache), and then
// the chunks still left in the other parts. A thread the machine holds up for a moment (a VM
// takes a core away for 10-20 us now and then) has its last chunks taken by the others instead of
// being waited for at the next barrier. What is computed for an index never depends on which
// thread takes it: every loop that runs on chunks writes per index (or per pair slot of its row).
//
// One queue per pass: reset() serially before the parallel region that runs it.
class ChunkQueue {
 public:
  ChunkQueue() = default;
  ChunkQueue(const ChunkQueue&) = delete;
  ChunkQueue& operator=(const ChunkQueue&) = delete;
  // Parts [bounds[q], bounds[q + 1]) in chunks of `chunk` (> 0) indices from each part's start.
  void reset(const RangeBounds& bounds, std::int32_t chunk) {
    bounds_ = &bounds;
    chunk_ = chunk;
    const size_t parts = bounds.size() - 1;
    if (cursors_.size() != parts) cursors_ = std::vector<Cursor>(parts);
    for (Cursor& c : cursors_) c.next.store(0, std::memory_order_relaxed);
  }
  int parts() const { return static_cast<int>(cursors_.size()); }
  // Takes the next chunk of part q into `r`; false when the part has none left.
  bool take(int q, IndexRange& r) {
    const std::int32_t c = cursors_[q].next.fetch_add(1, std::memory_order_relaxed);
    const std::int32_t first = (*bounds_)[q], last = (*bounds_)[q + 1];
    if (c >= (last - first + chunk_ - 1) / chunk_) return false;
    r.first = first + c * chunk_;
    r.last = std::min(last, r.first + chunk_);
    return true;
  }

 private:
  struct alignas(64) Cursor {  // one cache line each: the owner takes from it every chunk
    std::atomic<std::int32_t> next{0};
  };
  const RangeBounds* bounds_ = nullptr;
  std::int32_t chunk_ = 1;
  std::vector<Cursor> cursors_;
};

// Inside a parallel region: the calling thread's walk through a ChunkQueue, its own part first
// (thread t of a team of T starts at part t * parts / T, so a team of another size than the
// partition, a serial region included, still covers every part), then the others in turn.
//   for (ChunkCursor c(queue, ...); c.next(r);) for (i = r.first; i < r.last; ++i) ...
// (A range per chunk, not a visitor lambda: the loop bodies read the arrays through the
// captures' pointers otherwise, and settle10k ran 35 % slower.)
//
// With a ThreadSplit, and only when the team is the split's (a serial region's times say
// nothing about the balance), the time spent on each part's chunks is added to that part's busy
// time, whoever ran them: the split then still learns what each part costs. Waiting is not work.
class ChunkCursor {
 public:
  ChunkCursor(ChunkQueue& queue, ThreadSplit* split = nullptr, int threads = 0)
      : queue_(queue),
        parts_(queue.parts()),
        split_(split != nullptr && threads > 1 && omp_get_num_threads() == threads ? split
                                                                                   : nullptr) {
    const int team = omp_get_num_threads();
    start_ = omp_get_thread_num() * parts_ / team;
    if (split_ != nullptr) started_ = omp_get_wtime();
  }
  ChunkCursor(const ChunkCursor&) = delete;
  ChunkCursor& operator=(const ChunkCursor&) = delete;
  // The next chunk into `r`; false once every part is exhausted.
  bool next(IndexRange& r) {
    for (; visited_ < parts_; ++visited_) {
      const int q = (start_ + visited_) % parts_;
      if (queue_.take(q, r)) {
        if (q != timed_part_) switchTimedPart(q);
        return true;
      }
    }
    switchTimedPart(-1);
    return false;
  }

 private:
  void switchTimedPart(int q) {
    if (split_ == nullptr) return;
    const double now = omp_get_wtime();
    if (timed_part_ >= 0) split_->addBusy(timed_part_, now - started_);
    started_ = now;
    timed_part_ = q;
  }
  ChunkQueue& queue_;
  int parts_;
  ThreadSplit* split_;
  int start_ = 0;
  int visited_ = 0;      // parts found exhausted
  int timed_part_ = -1;  // the part whose chunks the clock is running for
  double started_ = 0;   // s, omp_get_wtime() when that began
};

}  // namespace graintwin::sim
