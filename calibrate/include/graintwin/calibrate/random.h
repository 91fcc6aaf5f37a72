// The calibration's random numbers: xoshiro256** seeded through SplitMix64, with its own
// uniform and normal draws so that a seed gives the same numbers with every standard library
// (std::normal_distribution's algorithm is implementation-defined).
#pragma once

#include <cstdint>

namespace graintwin::calibrate {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t next();                  // 64 uniform bits
  double uniform();                      // [0, 1), 53 random bits
  double normal();                       // standard normal (Box-Muller, both values used)
  std::uint64_t below(std::uint64_t n);  // uniform integer in [0, n), n > 0, unbiased

 private:
  std::uint64_t state_[4];
  double spareNormal_ = 0.0;
  bool hasSpare_ = false;
};

// A seed derived from `seed` and a stream index, so independent uses of one campaign seed
// (the design's scramble, the sampler's walkers, ...) draw unrelated numbers.
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

}  // namespace graintwin::calibrate
