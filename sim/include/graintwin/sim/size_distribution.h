// Particle size distributions, sampled reproducibly from a seed.
#pragma once

#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace graintwin::sim {

struct SizeDistributionDef {
  enum class Kind { constant, discrete, uniform, lognormal, normal };
  enum class Basis { number, mass };  // fractions/density by particle count or by mass

  Kind kind = Kind::constant;
  Basis basis = Basis::number;
  double radius = 2.5e-3;              // m, constant
  std::vector<double> radii;           // m, discrete classes
  std::vector<double> fractions;       // -, discrete class fractions (normalised on use)
  double min_radius = 0, max_radius = 0;  // m, uniform range; truncation for lognormal/normal
  double median_radius = 0;            // m, lognormal median
  double sigma = 0;                    // -, lognormal sigma of ln r
  double mean_radius = 0;              // m, normal mean
  double std_radius = 0;               // m, normal standard deviation
};

// A deterministic random source: mt19937_64 with our own (portable) conversion to [0, 1).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal();  // standard normal, Box-Muller
  // The full generator state as text, and back (checkpoints).
  std::string save() const;
  void restore(const std::string& state);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

// Validates `def` and returns a readable problem, or "" when it is valid.
std::string validate(const SizeDistributionDef& def);
// Draws `count` radii [m]. With Basis::mass the distribution describes mass fractions; the
// radii returned are per particle (number) so that their mass distribution follows it.
std::vector<double> sampleRadii(const SizeDistributionDef& def, size_t count, Random& random);
// Largest radius the distribution can produce [m].
double maxRadius(const SizeDistributionDef& def);

}  // namespace graintwin::sim
