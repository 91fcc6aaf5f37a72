// The threads' particle ranges (sim/src/work_partition.h): every particle in exactly one range,
// the ranges of about equal cost, their chunks handed out once each whatever the team size.
#include <omp.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "graintwin/sim/thread_split.h"
#include "work_partition.h"

using graintwin::sim::balancedRanges;
using graintwin::sim::ChunkCursor;
using graintwin::sim::ChunkQueue;
using graintwin::sim::IndexRange;
using graintwin::sim::RangeBounds;

namespace {

// Cost of each part, summed independently of the partition code.
std::vector<double> partCosts(const RangeBounds& b, const std::vector<double>& cost) {
  std::vector<double> sums;
  for (size_t q = 0; q + 1 < b.size(); ++q) {
    double s = 0;
    for (std::int32_t i = b[q]; i < b[q + 1]; ++i) s += cost[i];
    sums.push_back(s);
  }
  return sums;
}

}  // namespace

TEST_CASE("balanced ranges split the cost evenly, a heavy bottom layer included",
          "[sim][partition]") {
  const std::int32_t n = 10000;
  // A bed whose first 2,000 particles (the bottom layers) cost ten times the rest.
  std::vector<double> cost(n, 1.0);
  for (std::int32_t i = 0; i < 2000; ++i) cost[i] = 10.0;
  const double total = 2000 * 10.0 + 8000 * 1.0;
  for (int parts : {1, 2, 3, 7}) {
    const RangeBounds b = balancedRanges(n, parts, [&](std::int32_t i) { return cost[i]; });
    REQUIRE(b.size() == static_cast<size_t>(parts) + 1);
    CHECK(b.front() == 0);
    CHECK(b.back() == n);
    for (size_t q = 0; q + 1 < b.size(); ++q) CHECK(b[q] <= b[q + 1]);
    // Each part within one particle's cost of its share.
    for (double s : partCosts(b, cost)) CHECK(std::abs(s - total / parts) <= 10.0);
  }
  // Two parts of a uniform cost: 5,000 each, not the 5,120 / 4,880 of chunks of 256.
  const RangeBounds even = balancedRanges(n, 2, [](std::int32_t) { return 1.0; });
  CHECK(even[1] == 5000);
}

TEST_CASE("balanced ranges of fewer particles than parts leave parts empty", "[sim][partition]") {
  const RangeBounds b = balancedRanges(3, 5, [](std::int32_t) { return 1.0; });
  REQUIRE(b.size() == 6);
  CHECK(b.front() == 0);
  CHECK(b.back() == 3);
  for (size_t q = 0; q + 1 < b.size(); ++q) CHECK(b[q] <= b[q + 1]);
  const RangeBounds none = balancedRanges(0, 2, [](std::int32_t) { return 1.0; });
  CHECK(none == RangeBounds{0, 0, 0});
}

TEST_CASE("the chunks of a partition reach every index once, for any team", "[sim][partition]") {
  const std::int32_t n = 1001;
  const RangeBounds b = balancedRanges(n, 4, [](std::int32_t i) { return 1.0 + i % 7; });
  for (int team : {1, 2, 3, 4, 6}) {
    for (std::int32_t chunk : {1, 16, 128, 2000}) {
      std::vector<int> visits(n, 0);
      std::vector<IndexRange> serial_order;  // a team of one: every chunk in turn
      int bad_chunks = 0;                    // empty or oversized (Catch2 checks only outside)
      ChunkQueue queue;
      queue.reset(b, chunk);
#pragma omp parallel num_threads(team) reduction(+ : bad_chunks)
      {
        IndexRange r;
        for (ChunkCursor cursor(queue); cursor.next(r);) {
          if (r.first >= r.last || r.last - r.first > chunk) ++bad_chunks;
          if (omp_get_num_threads() == 1) serial_order.push_back(r);
          for (std::int32_t i = r.first; i < r.last; ++i) {
#pragma omp atomic
            ++visits[i];
          }
        }
      }
      CHECK(bad_chunks == 0);
      for (std::int32_t i = 0; i < n; ++i) CHECK(visits[i] == 1);
      // One thread alone walks the parts in order, each chunk where the last one ended.
      for (size_t k = 1; k < serial_order.size(); ++k)
        CHECK(serial_order[k].first == serial_order[k - 1].last);
    }
  }
}

TEST_CASE("a thread held up has its chunks taken by the others, each once", "[sim][partition]") {
  const std::int32_t n = 4000;
  const RangeBounds b = balancedRanges(n, 2, [](std::int32_t) { return 1.0; });
  ChunkQueue queue;
  queue.reset(b, 100);
  std::vector<int> taken_by(n, -1);
  int granted = 0;
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    granted = omp_get_num_threads();
    // Thread 1 takes its first chunk and stops until thread 0 has run out of work.
    IndexRange r;
    ChunkCursor cursor(queue);
    const bool held = omp_get_thread_num() == 1;
    bool got = cursor.next(r);
    if (held && got) {
      for (std::int32_t i = r.first; i < r.last; ++i) taken_by[i] = 1;
      got = false;
    }
#pragma omp barrier
    if (!held)
      for (; got; got = cursor.next(r))
        for (std::int32_t i = r.first; i < r.last; ++i) taken_by[i] = 0;
#pragma omp barrier
    if (held)
      while (cursor.next(r))
        for (std::int32_t i = r.first; i < r.last; ++i) taken_by[i] = 1;
  }
  for (std::int32_t i = 0; i < n; ++i) CHECK(taken_by[i] >= 0);
  if (granted == 2) {
    // Thread 0 did its own 2,000 and all of thread 1's but the first chunk.
    CHECK(std::count(taken_by.begin(), taken_by.end(), 1) == 100);
    CHECK(taken_by[2000] == 1);
    CHECK(taken_by[2100] == 0);
  }
}

TEST_CASE("time spent on a range's chunks counts for that range, whoever ran them",
          "[sim][partition]") {
  using graintwin::sim::ThreadSplit;
  ThreadSplit split;
  split.reset(std::vector<double>(4000, 1.0), 2);
  ChunkQueue queue;
  queue.reset(split.bounds(), 200);  // 10 chunks per part
  int granted = 0;
  auto spin = [](double seconds) {
    const double until = omp_get_wtime() + seconds;
    while (omp_get_wtime() < until) {
    }
  };
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    granted = omp_get_num_threads();
    // Thread 0 runs every chunk, its own part's at 0.4 ms each, then part 1's at 1.6 ms; thread 1
    // takes none. Charged by thread, part 0 would get everything. (Part 1 costs 4x part 0, and
    // the check asks 1.5x: the margin is for a loaded machine, where the scheduler stretches
    // some spins, as under ctest -j beside the simulation tests.)
    if (omp_get_thread_num() == 0) {
      IndexRange r;
      for (ChunkCursor cursor(queue, &split, 2); cursor.next(r);)
        spin(r.first < split.bounds()[1] ? 0.4e-3 : 1.6e-3);
    }
  }
  if (granted == 2) {
    CHECK(split.busySeconds(0) >= 3.9e-3);
    CHECK(split.busySeconds(1) >= 15.9e-3);
    CHECK(split.busySeconds(1) > 1.5 * split.busySeconds(0));
  }
}

namespace {

// Feeds the split the busy times a work of true cost `work` per particle would take.
void timeParts(graintwin::sim::ThreadSplit& split, const std::vector<double>& work) {
  const RangeBounds& b = split.bounds();
  for (size_t q = 0; q + 1 < b.size(); ++q) {
    double seconds = 0;
    for (std::int32_t i = b[q]; i < b[q + 1]; ++i) seconds += work[i] * 1e-6;
    split.addBusy(static_cast<int>(q), seconds);
  }
  split.stepTimed();
}

}  // namespace

TEST_CASE("the thread split learns a cost its estimate missed and keeps it through a reorder",
          "[sim][partition]") {
  using graintwin::sim::ThreadSplit;
  const std::int32_t n = 1000;
  // The estimate says every particle costs the same; in truth the upper 500 cost three times as
  // much (as the upper half of a settled bed does): equal work splits at 500 + 500 / 3 = 667.
  std::vector<double> work(n, 1.0);
  for (std::int32_t i = 500; i < n; ++i) work[i] = 3.0;
  ThreadSplit split;
  split.reset(std::vector<double>(n, 1.0), 2);
  REQUIRE(split.fits(n, 2));
  CHECK(split.bounds()[1] == 500);
  // Fewer timed steps than asked for: no move, however uneven.
  timeParts(split, work);
  CHECK_FALSE(split.rebalance(0.02, 2));
  int moves = 0;
  for (int round = 0; round < 40; ++round) {
    timeParts(split, work);
    moves += split.rebalance(0.02, 1) ? 1 : 0;
  }
  CHECK(moves >= 3);
  CHECK(std::abs(split.bounds()[1] - 667) <= 15);
  // Balanced within the tolerance: another interval leaves the bounds where they are.
  timeParts(split, work);
  CHECK_FALSE(split.rebalance(0.02, 1));
  // A list build that reverses the order: the dear particles are now the first 500, and the
  // split follows them without timing anything (1000 - 667 = 333).
  std::vector<std::int32_t> reversed(n);
  for (std::int32_t k = 0; k < n; ++k) reversed[k] = n - 1 - k;
  const std::int32_t before = split.bounds()[1];
  split.reorder(reversed);
  CHECK(std::abs(split.bounds()[1] - (n - before)) <= 2);
  // Nothing timed (a serial stretch): no change.
  CHECK_FALSE(split.rebalance(0.02, 1));
  // 100 particles added since: they take the mean cost.
  std::vector<std::int32_t> grown(n + 100);
  for (std::int32_t k = 0; k < n + 100; ++k) grown[k] = k;
  split.reorder(grown);
  CHECK(split.fits(n + 100, 2));
}
