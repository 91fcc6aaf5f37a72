// A synthetic load-platform signal with the physics of rigs.md, for the compare tests.
#pragma once

#include <cmath>
#include <random>

#include "graintwin/core/time_series.h"

namespace graintwin::compare::test {

constexpr double kG = 9.80665;

struct Platform {
  double flow = 0.5;   // kg/s
  double mass = 1.0;   // kg
  double drop = 0.2;   // m, outlet to platform
  double gate = 0.0;   // s, gate opening on this signal's clock
  double noise = 0.0;  // N, Gaussian sigma
  double fallTime() const { return std::sqrt(2 * drop / kG); }
  // Nothing until t_f, a step W g t_f, a slope W g, then the discharged weight.
  double force(double t) const {
    const double s = t - gate, tf = fallTime();
    if (s < tf) return 0;
    if (s < mass / flow + tf) return flow * kG * tf + flow * kG * (s - tf);
    return mass * kG;
  }
  TimeSeries signal(double t0, double t1, double dt, unsigned seed) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0, noise);
    TimeSeries out{"force_time", "N", {}, {}};
    for (double t = t0; t <= t1 + 1e-12; t += dt) out.push(t, force(t) + (noise > 0 ? n(rng) : 0));
    return out;
  }
};

}  // namespace graintwin::compare::test
