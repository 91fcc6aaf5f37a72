#include "graintwin/sim/thread_split.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "work_partition.h"

namespace graintwin::sim {

void ThreadSplit::reset(std::vector<double> cost, int parts) {
  cost_ = std::move(cost);
  busy_.assign(static_cast<size_t>(std::max(parts, 1)), Busy{});
  timed_steps_ = 0;
  split();
}

void ThreadSplit::clear() {
  cost_.clear();
  bounds_.clear();
  busy_.clear();
  timed_steps_ = 0;
}

void ThreadSplit::clearBusy() {
  for (Busy& b : busy_) b = Busy{};
  timed_steps_ = 0;
}

void ThreadSplit::addBusy(int part, double seconds) {
#pragma omp atomic
  busy_[part].seconds += seconds;
}

bool ThreadSplit::fits(std::int32_t n, int parts) const {
  return !bounds_.empty() && bounds_.back() == n && static_cast<int>(bounds_.size()) == parts + 1;
}

void ThreadSplit::reorder(const std::vector<std::int32_t>& old_of) {
  const size_t known = cost_.size();
  const double mean =
      known > 0 ? std::accumulate(cost_.begin(), cost_.end(), 0.0) / static_cast<double>(known)
                : 1.0;
  std::vector<double> cost(old_of.size());
  for (size_t k = 0; k < old_of.size(); ++k) {
    const auto old = static_cast<size_t>(old_of[k]);
    cost[k] = old < known ? cost_[old] : mean;
  }
  cost_ = std::move(cost);
  // The busy times so far stay: the carried costs move the bounds by a few particles at most,
  // and a flowing bed rebuilds every ~20 steps, more often than a rebalance could wait for.
  split();
}

void ThreadSplit::split() {
  bounds_ = balancedRanges(static_cast<std::int32_t>(cost_.size()), static_cast<int>(busy_.size()),
                           [&](std::int32_t i) { return cost_[i]; });
}

bool ThreadSplit::rebalance(double tolerance, std::int64_t min_steps) {
  const size_t parts = busy_.size();
  // Too few steps timed (since the last correction, or the start): a few steps' times are noise.
  if (parts < 2 || cost_.empty() || timed_steps_ < min_steps) return false;
  double total_busy = 0, total_cost = 0;
  std::vector<double> part_cost(parts, 0.0);
  for (size_t q = 0; q < parts; ++q) {
    total_busy += busy_[q].seconds;
    for (std::int32_t i = bounds_[q]; i < bounds_[q + 1]; ++i) part_cost[q] += cost_[i];
    total_cost += part_cost[q];
  }
  const double mean_busy = total_busy / static_cast<double>(parts);
  bool uneven = false;
  for (const Busy& b : busy_)
    uneven = uneven || std::abs(b.seconds - mean_busy) > tolerance * mean_busy;
  if (!(total_busy > 0)) return false;  // not timed (the loops ran serially)
  if (!uneven) {
    clearBusy();
    return false;
  }
  // Time per unit cost in each part against the whole: a part that took longer than its cost
  // said holds dearer particles. Half the correction (the square root) and clamped, so that one
  // disturbed interval (a core taken away for a moment: +-15 % on this machine) moves the split
  // a little; intervals of steady work converge on the balance within a few corrections.
  const double mean_rate = total_busy / total_cost;
  for (size_t q = 0; q < parts; ++q) {
    if (!(part_cost[q] > 0)) continue;
    const double factor =
        std::clamp(std::sqrt(busy_[q].seconds / part_cost[q] / mean_rate), 0.7, 1.4);
    for (std::int32_t i = bounds_[q]; i < bounds_[q + 1]; ++i) cost_[i] *= factor;
  }
  clearBusy();
  // Back to mean 1, so that many corrections never drift the costs towards under- or overflow
  // (and a cost gone non-finite, which would hand one part everything, starts over uniform).
  const double sum = std::accumulate(cost_.begin(), cost_.end(), 0.0);
  const double scale = static_cast<double>(cost_.size()) / sum;
  for (double& c : cost_) c = std::isfinite(scale) && scale > 0 ? c * scale : 1.0;
  const std::vector<std::int32_t> before = bounds_;
  split();
  return bounds_ != before;
}

}  // namespace graintwin::sim
