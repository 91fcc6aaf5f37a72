#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "graintwin/core/pile_profile.h"

using namespace graintwin;

namespace {
// A cone of slope angle `angle` and height H, axis at x0, sampled every 1 mm, flat cap removed.
PileProfile cone(double angle, double height, double x0, double dx = 1e-3) {
  PileProfile p;
  const double half_base = height / std::tan(angle);
  for (double x = x0 - 1.5 * half_base; x <= x0 + 1.5 * half_base; x += dx) {
    p.x.push_back(x);
    p.h.push_back(std::max(0.0, height - std::abs(x - x0) * std::tan(angle)));
  }
  return p;
}
}  // namespace

TEST_CASE("flank fit recovers the angle, height and base of an exact cone", "[core][pile]") {
  const double angle = 32.0 * std::numbers::pi / 180;
  const PileProfile p = cone(angle, 0.05, 0.013);
  const PileObservables obs = measurePile(p);
  CHECK(obs.axis_x == Approx(0.013).margin(2e-4));
  CHECK(obs.pile_height == Approx(0.05).margin(1e-3));
  CHECK(obs.left.angle == Approx(angle).margin(1e-6));
  CHECK(obs.right.angle == Approx(angle).margin(1e-6));
  CHECK(obs.base_diameter == Approx(2 * 0.05 / std::tan(angle)).margin(2.5e-3));
  CHECK(obs.angle_fit_stderr < 1e-9);
  CHECK(obs.warnings.empty());
}

TEST_CASE("flank fit standard error matches an independent computation", "[core][pile]") {
  // Noisy flank with known residuals: slope stderr = sqrt(SSR/(n-2)/Sxx).
  PileProfile p;
  const double noise[] = {1e-4, -2e-4, 1.5e-4, -1e-4, 0.5e-4, -0.5e-4, 2e-4, -1.5e-4};
  for (int i = 0; i < 8; ++i) {  // right flank only, slope -1
    p.x.push_back(0.01 + i * 0.005);
    p.h.push_back(0.05 - (0.01 + i * 0.005) + noise[i]);
  }
  const FlankFit fit = fitFlank(p, 0.0, 0.05, false, {0.0, 1.0});
  REQUIRE(fit.points == 8);
  double mx = 0, my = 0;
  for (int i = 0; i < 8; ++i) { mx += p.x[i] / 8; my += p.h[i] / 8; }
  double sxx = 0, sxy = 0;
  for (int i = 0; i < 8; ++i) { sxx += (p.x[i] - mx) * (p.x[i] - mx); sxy += (p.x[i] - mx) * (p.h[i] - my); }
  const double b = sxy / sxx, a = my - b * mx;
  double ssr = 0;
  for (int i = 0; i < 8; ++i) ssr += std::pow(p.h[i] - a - b * p.x[i], 2);
  CHECK(fit.slope == Approx(b));
  CHECK(fit.angle_stderr == Approx(std::sqrt(ssr / 6 / sxx) / (1 + b * b)));
  CHECK(fit.angle == Approx(std::atan(-b)));
}

TEST_CASE("a flat layer gives no valid flank and says so", "[core][pile]") {
  PileProfile p;
  for (int i = 0; i < 50; ++i) { p.x.push_back(i * 1e-3); p.h.push_back(0.01); }
  const PileObservables obs = measurePile(p);
  CHECK_FALSE(obs.left.valid);
  CHECK_FALSE(obs.right.valid);
  CHECK(obs.warnings.size() == 2);
}
