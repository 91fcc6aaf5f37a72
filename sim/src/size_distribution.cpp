#include "graintwin/sim/size_distribution.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

#include "graintwin/core/error.h"

namespace graintwin::sim {

double Random::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0) u1 = uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2 * std::numbers::pi * u2);
  has_spare_ = true;
  return r * std::cos(2 * std::numbers::pi * u2);
}

std::string Random::save() const {
  std::ostringstream s;
  s.precision(17);
  s << engine_ << ' ' << has_spare_ << ' ' << spare_;
  return s.str();
}

void Random::restore(const std::string& state) {
  std::istringstream s(state);
  s >> engine_ >> has_spare_ >> spare_;
}

using Kind = SizeDistributionDef::Kind;
using Basis = SizeDistributionDef::Basis;

namespace {

// Below this share of the untruncated law's probability in [min_radius, max_radius] the
// rejection sampling (drawRaw) would need millions of draws per radius, or never end.
constexpr double kMinWindowProbability = 1e-6;

// P(a <= Z <= b) for a standard normal Z, from the tail nearer the window (no cancellation of
// two values close to 1). With `spread` = 0 the law is a point at `centre`.
double windowProbability(double centre, double spread, double lo, double hi) {
  if (!(spread > 0)) return centre >= lo && centre <= hi ? 1.0 : 0.0;
  const double a = (lo - centre) / spread, b = (hi - centre) / spread;
  if (!(a <= b)) return 0.0;  // NaN: an infinite spread or centre
  const double s = std::numbers::sqrt2;
  return a > 0 ? 0.5 * (std::erfc(a / s) - std::erfc(b / s))
               : 0.5 * (std::erfc(-b / s) - std::erfc(-a / s));
}

std::string emptyWindow(const std::string& law, double p, double lo, double hi) {
  std::ostringstream s;
  s.precision(6);
  s << "the truncation window min_radius_m..max_radius_m = " << lo << ".." << hi << " m holds "
    << (p > 0 ? "only " : "") << p << " of the " << law
    << " probability (at least 1e-6 needed): no radius could be drawn; move the window onto the "
       "distribution or the distribution into the window (are the radii in metres?)";
  return s.str();
}

}  // namespace

std::string validate(const SizeDistributionDef& d) {
  switch (d.kind) {
    case Kind::constant:
      if (!(d.radius > 0)) return "radius must be > 0";
      break;
    case Kind::discrete:
      if (d.radii.empty()) return "discrete distribution needs at least one radius";
      if (d.radii.size() != d.fractions.size()) return "radii and fractions must have the same length";
      for (double r : d.radii)
        if (!(r > 0)) return "every radius must be > 0";
      for (double f : d.fractions)
        if (!(f >= 0)) return "every fraction must be >= 0";
      if (!(std::accumulate(d.fractions.begin(), d.fractions.end(), 0.0) > 0))
        return "fractions must not all be 0";
      break;
    case Kind::uniform:
      if (!(d.min_radius > 0 && d.max_radius >= d.min_radius))
        return "uniform needs 0 < min_radius <= max_radius";
      break;
    case Kind::lognormal:
      if (!(d.median_radius > 0 && d.sigma >= 0)) return "lognormal needs median_radius > 0, sigma >= 0";
      if (!(d.min_radius > 0 && d.max_radius >= d.min_radius))
        return "lognormal needs truncation 0 < min_radius <= max_radius";
      if (const double p = d.sigma > 0
                               ? windowProbability(std::log(d.median_radius), d.sigma,
                                                   std::log(d.min_radius), std::log(d.max_radius))
                               : windowProbability(d.median_radius, 0, d.min_radius, d.max_radius);
          !(p >= kMinWindowProbability))
        return emptyWindow("lognormal's (median_radius_m, sigma)", p, d.min_radius, d.max_radius);
      break;
    case Kind::normal:
      if (!(d.mean_radius > 0 && d.std_radius >= 0)) return "normal needs mean_radius > 0, std_radius >= 0";
      if (!(d.min_radius > 0 && d.max_radius >= d.min_radius))
        return "normal needs truncation 0 < min_radius <= max_radius";
      if (const double p =
              windowProbability(d.mean_radius, d.std_radius, d.min_radius, d.max_radius);
          !(p >= kMinWindowProbability))
        return emptyWindow("normal's (mean_radius_m, std_radius_m)", p, d.min_radius, d.max_radius);
      break;
  }
  return "";
}

double maxRadius(const SizeDistributionDef& d) {
  switch (d.kind) {
    case Kind::constant: return d.radius;
    case Kind::discrete: return *std::max_element(d.radii.begin(), d.radii.end());
    default: return d.max_radius;
  }
}

namespace {

// One draw from the distribution as written (number or mass density), truncated.
double drawRaw(const SizeDistributionDef& d, Random& random) {
  switch (d.kind) {
    case Kind::uniform: return random.uniform(d.min_radius, d.max_radius);
    case Kind::lognormal:
      for (;;) {
        const double r = d.median_radius * std::exp(d.sigma * random.normal());
        if (r >= d.min_radius && r <= d.max_radius) return r;
      }
    case Kind::normal:
      for (;;) {
        const double r = d.mean_radius + d.std_radius * random.normal();
        if (r >= d.min_radius && r <= d.max_radius) return r;
      }
    default: return d.radius;
  }
}

}  // namespace

std::vector<double> sampleRadii(const SizeDistributionDef& d, size_t count, Random& random) {
  const std::string problem = validate(d);
  GT_ASSERT(problem.empty());
  std::vector<double> out;
  out.reserve(count);
  if (d.kind == Kind::constant) {
    out.assign(count, d.radius);
    return out;
  }
  if (d.kind == Kind::discrete) {
    // Number fractions: by mass, class k's number share is proportional to f_k / r_k^3.
    std::vector<double> weight(d.radii.size());
    for (size_t k = 0; k < weight.size(); ++k)
      weight[k] = d.basis == Basis::mass ? d.fractions[k] / std::pow(d.radii[k], 3) : d.fractions[k];
    const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
    // Deterministic counts (largest remainders) so small samples match the fractions, then a
    // shuffle so classes are mixed in space.
    std::vector<size_t> n(weight.size());
    std::vector<std::pair<double, size_t>> remainder;
    size_t assigned = 0;
    for (size_t k = 0; k < weight.size(); ++k) {
      const double exact = count * weight[k] / total;
      n[k] = static_cast<size_t>(std::floor(exact));
      assigned += n[k];
      remainder.push_back({exact - n[k], k});
    }
    std::stable_sort(remainder.begin(), remainder.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (size_t m = 0; assigned < count; ++m, ++assigned) ++n[remainder[m % remainder.size()].second];
    for (size_t k = 0; k < n.size(); ++k) out.insert(out.end(), n[k], d.radii[k]);
    for (size_t i = out.size(); i > 1; --i) {
      const size_t j = static_cast<size_t>(random.uniform() * i);
      std::swap(out[i - 1], out[std::min(j, i - 1)]);
    }
    return out;
  }
  // Continuous laws. By mass: the number density is the mass density / r^3; rejection
  // sampling with acceptance (r_min / r)^3.
  while (out.size() < count) {
    const double r = drawRaw(d, random);
    if (d.basis == Basis::mass) {
      const double accept = std::pow(d.min_radius / r, 3);
      if (random.uniform() >= accept) continue;
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace graintwin::sim
