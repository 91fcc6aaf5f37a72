// Force-time alignment on synthetic platform signals with a known clock shift.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "graintwin/compare/force_alignment.h"
#include "graintwin/compare/resample.h"
#include "graintwin/core/error.h"
#include "platform_signal.h"

using namespace graintwin;
using namespace graintwin::compare;
using graintwin::compare::test::Platform;

namespace {

constexpr double dt = 1e-3;  // s, both loggers

// Experiment: gate at t = 0 on its clock, noisy. Simulation: the same rig, noise-free or with
// little noise, on a clock whose zero lies `shift` before the experiment's
// (t_experiment = t_simulation + shift).
struct Pair {
  TimeSeries experiment, simulation;
};

Pair shiftedPair(double shift, double exp_noise, double sim_noise) {
  Platform exp;
  exp.noise = exp_noise;
  Platform sim = exp;
  sim.noise = sim_noise;
  sim.gate = shift;  // the gate opens `shift` after the simulation clock's zero
  return {exp.signal(-0.5, 3.0, dt, 11), sim.signal(0.0, 3.0, dt, 12)};
}

}  // namespace

TEST_CASE("force alignment recovers a known shift within one sample by both methods",
          "[compare][alignment]") {
  // The simulated signal's clock lags: its gate opens 43.7 ms after its zero.
  const double true_shift = -0.0437;
  const Pair p = shiftedPair(-true_shift, 0.02, 0.005);
  const ForceAlignment a = alignForceTime(p.experiment, p.simulation);
  INFO("onset " << a.onset.shift << " +- " << a.onset.uncertainty << ", xcorr "
                << a.cross_correlation.shift << " +- " << a.cross_correlation.uncertainty << " psr "
                << a.cross_correlation.conditioning);
  REQUIRE(a.onset.valid);
  REQUIRE(a.cross_correlation.valid);
  CHECK(std::abs(a.onset.shift - true_shift) < dt);
  CHECK(std::abs(a.cross_correlation.shift - true_shift) < dt);
  REQUIRE(a.valid());
  CHECK(std::abs(a.shift - true_shift) < dt);
  // The chosen one is the one with the smaller uncertainty.
  const ShiftEstimate& best =
      a.onset.uncertainty <= a.cross_correlation.uncertainty ? a.onset : a.cross_correlation;
  CHECK(a.chosen == best.method);
  CHECK(a.shift_uncertainty == best.uncertainty);
  // Uncertainties are sub-sample here and honest: the error within 4 sigma (or 0.3 sample).
  CHECK(std::abs(a.onset.shift - true_shift) < std::max(4 * a.onset.uncertainty, 0.3 * dt));
}

TEST_CASE("force alignment: positive shift and a noise-free simulation", "[compare][alignment]") {
  const double true_shift = 0.1213;  // the experiment's clock lags the simulation's
  const Pair p = shiftedPair(-true_shift, 0.03, 0.0);
  const ForceAlignment a = alignForceTime(p.experiment, p.simulation);
  CHECK(std::abs(a.onset.shift - true_shift) < dt);
  CHECK(std::abs(a.cross_correlation.shift - true_shift) < dt);
  CHECK(std::abs(a.shift - true_shift) < dt);
}

TEST_CASE("a long search range (coarse pass first) still recovers the shift within a sample",
          "[compare][alignment]") {
  const double fine = 2e-4;  // s: 5 kHz, +-0.75 s = 7500 lags, above the full-resolution limit
  Platform exp;
  exp.noise = 0.02;
  Platform sim = exp;
  sim.noise = 0;
  sim.gate = 0.0731;
  const ForceAlignment a =
      alignForceTime(exp.signal(-0.5, 3.0, fine, 21), sim.signal(0.0, 3.0, fine, 22));
  REQUIRE(a.cross_correlation.valid);
  CHECK(std::abs(a.cross_correlation.shift + 0.0731) < fine);
  CHECK(std::abs(a.shift + 0.0731) < fine);
}

TEST_CASE("a clock offset beyond the search range is found about the onset shift",
          "[compare][alignment]") {
  // The lab clock starts 1.6 s before the gate; the simulation's range is +-0.75 s.
  Platform exp;
  exp.noise = 0.02;
  exp.gate = 1.6;
  Platform sim = exp;
  sim.noise = 0;
  sim.gate = 0;
  const ForceAlignment a =
      alignForceTime(exp.signal(0.0, 4.5, dt, 31), sim.signal(0.0, 3.0, dt, 32));
  REQUIRE(a.onset.valid);
  REQUIRE(a.cross_correlation.valid);
  CHECK(std::abs(a.cross_correlation.shift - 1.6) < dt);
  CHECK(std::abs(a.shift - 1.6) < dt);
}

TEST_CASE("impact spikes on the simulated signal leave both estimates usable",
          "[compare][alignment]") {
  Pair p = shiftedPair(0.0437, 0.02, 0.05);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  size_t spikes = 0;
  for (size_t i = 0; i < p.simulation.size(); ++i)
    if (p.simulation.time[i] > 0.25 && u(rng) < 0.01) {  // 1 % of the samples, +2 to +4 N
      p.simulation.value[i] += 2 + 2 * u(rng);
      ++spikes;
    }
  REQUIRE(spikes > 20);
  const ForceAlignment a = alignForceTime(p.experiment, p.simulation);
  REQUIRE(a.onset.valid);
  REQUIRE(a.cross_correlation.valid);  // the running median takes the spikes out
  CHECK(a.cross_correlation.conditioning > 3);
  CHECK(std::abs(a.onset.shift + 0.0437) < dt);
  CHECK(std::abs(a.cross_correlation.shift + 0.0437) < dt);
}

TEST_CASE("a finer-sampled noisy simulation is averaged onto the common base",
          "[compare][alignment]") {
  Platform exp;  // 1 kHz, noise-free
  Platform sim = exp;
  sim.noise = 0.05;  // N, at 10 kHz: a mean of ~10 samples per common sample
  const ForceAlignment a =
      alignForceTime(exp.signal(-0.5, 3.0, dt, 41), sim.signal(0.0, 3.0, dt / 10, 42));
  REQUIRE(a.base.interval == Approx(dt));
  REQUIRE(a.valid());
  CHECK(std::abs(a.shift) < dt);
  // The residual off the two steps is the averaged noise: sigma / sqrt(11) (+- dt / 2 holds
  // 11 samples at 0.1 ms), not sigma.
  double sum = 0;
  size_t n = 0;
  for (size_t k = 0; k < a.base.count; ++k) {
    const double t = a.base.time(k);
    if (std::abs(t - exp.fallTime()) < 5 * dt || std::abs(t - exp.fallTime() - 2.0) < 5 * dt)
      continue;
    sum += std::pow(a.simulation_aligned.value[k] - a.experiment_aligned.value[k], 2);
    ++n;
  }
  CHECK(std::sqrt(sum / n) == Approx(0.05 / std::sqrt(11.0)).epsilon(0.15));
}

TEST_CASE("averaging before resampling", "[compare][resample]") {
  TimeSeries fine{"f", "N", {}, {}};
  for (int i = 0; i <= 100; ++i) fine.push(i * 0.1, i % 2 ? 1.0 : -1.0);  // +-1 alternating
  const TimeSeries avg = averagedOver(fine, 1.0);  // 11 samples per window: mean -1/11 or +1/11
  CHECK(std::abs(avg.value[50]) == Approx(1.0 / 11));
  CHECK(averagedOver(fine, 0.12).value[50] == fine.value[50]);  // not finer: unchanged
}

TEST_CASE("platform anchors follow the physics of rigs.md", "[compare][alignment]") {
  Platform rig;  // W = 0.5 kg/s, h = 0.2 m
  rig.noise = 0.01;
  const TimeSeries f = rig.signal(-0.5, 3.0, dt, 5);
  const PlatformAnchors a = measureAnchors(f, {});
  const double tf = rig.fallTime();
  REQUIRE(a.arrival_found);
  REQUIRE(a.steady_found);
  CHECK(a.arrival_time == Approx(tf).margin(dt));
  CHECK(a.steady_slope == Approx(rig.flow * test::kG).epsilon(0.01));      // W g
  CHECK(a.step_height == Approx(rig.flow * test::kG * tf).epsilon(0.02));  // W g t_f
  CHECK(a.implied_fall_time == Approx(tf).epsilon(0.02));
  CHECK(a.zero_crossing_time == Approx(0.0).margin(0.005));  // the gate opening
  CHECK(a.final_force == Approx(rig.mass * test::kG).epsilon(0.005));
  CHECK(a.onset_snr == Approx(a.step_height / a.noise_sigma));
  CHECK(a.noise_sigma == Approx(0.01).epsilon(0.25));
}

TEST_CASE("a short fall on a long signal without samples before the gate", "[compare][alignment]") {
  Platform rig;
  rig.drop = 0.01;  // t_f = 45 ms: fewer samples before the arrival than n / 50
  rig.mass = 4.0;   // 8 s of flow
  const TimeSeries f = rig.signal(0.0, 10.0, dt, 9);
  const PlatformAnchors a = measureAnchors(f, {});
  REQUIRE(a.arrival_found);
  CHECK(a.arrival_time == Approx(rig.fallTime()).margin(dt));
  CHECK(a.steady_slope == Approx(rig.flow * test::kG).epsilon(0.01));
}

TEST_CASE("the anchor shift agrees with the true shift", "[compare][alignment]") {
  const double true_shift = 0.05;
  const Pair p = shiftedPair(-true_shift, 0.02, 0.0);
  const ForceAlignment a = alignForceTime(p.experiment, p.simulation);
  REQUIRE(a.anchor.valid);
  CHECK(std::abs(a.anchor.shift - true_shift) < 3 * dt);
  CHECK(a.warnings.empty());
}

TEST_CASE("onset is refused when the step is lost in noise and cross-correlation is used",
          "[compare][alignment]") {
  const double true_shift = 0.02;
  const Pair p = shiftedPair(-true_shift, 0.4, 0.0);  // step ~1 N, noise 0.4 N: SNR ~2.5
  ForceAlignmentSettings settings;
  settings.smoothing = 0.015;  // s: 15 samples before differentiating such a noisy signal
  const ForceAlignment a = alignForceTime(p.experiment, p.simulation, settings);
  CHECK_FALSE(a.onset.valid);
  CHECK(a.onset.conditioning < 5);
  INFO("xcorr " << a.cross_correlation.shift << " psr " << a.cross_correlation.conditioning
                << " peak " << a.cross_correlation.peak_correlation);
  REQUIRE(a.cross_correlation.valid);
  CHECK(a.chosen == "cross-correlation");
  CHECK(std::abs(a.shift - true_shift) < 5 * dt);
}

TEST_CASE("the aligned window holds both signals on one base", "[compare][alignment]") {
  const double true_shift = 0.03;
  const Pair p = shiftedPair(-true_shift, 0.0, 0.0);
  const ForceAlignment a = alignForceTime(p.experiment, p.simulation);
  REQUIRE(a.base.count > 1000);
  CHECK(a.base.interval == Approx(dt));
  REQUIRE(a.experiment_aligned.size() == a.base.count);
  REQUIRE(a.simulation_aligned.size() == a.base.count);
  // Noise-free and aligned: the residual is only the sub-sample error at the two steps.
  double worst_off_steps = 0;
  Platform rig;
  for (size_t k = 0; k < a.base.count; ++k) {
    const double t = a.base.time(k);
    if (std::abs(t - rig.fallTime()) < 3 * dt || std::abs(t - rig.fallTime() - 2.0) < 3 * dt)
      continue;
    worst_off_steps = std::max(
        worst_off_steps, std::abs(a.experiment_aligned.value[k] - a.simulation_aligned.value[k]));
  }
  CHECK(worst_off_steps < rig.flow * test::kG * 2 * dt);  // slope x the shift error bound
}

TEST_CASE("force alignment refuses signals it cannot align", "[compare][alignment]") {
  TimeSeries short_signal{"force_time", "N", {0, 1, 2}, {0, 0, 1}};
  const Pair p = shiftedPair(0, 0.01, 0);
  CHECK_THROWS_AS(alignForceTime(short_signal, p.simulation), InputError);
  TimeSeries backwards = p.experiment;
  std::swap(backwards.time[10], backwards.time[11]);
  try {
    alignForceTime(backwards, p.simulation);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.location().key == "experiment.force_time");
    CHECK_THAT(e.detail(), Catch::Contains("sample 11"));
  }
}

TEST_CASE("linear resampling and the common time base", "[compare][resample]") {
  const TimeSeries a{"a", "N", {0.0, 1.0, 2.0, 4.0}, {0.0, 10.0, 20.0, 0.0}};
  CHECK(*interpolateAt(a, 0.25) == Approx(2.5));
  CHECK(*interpolateAt(a, 3.0) == Approx(10.0));
  CHECK(*interpolateAt(a, 4.0) == Approx(0.0));
  CHECK_FALSE(interpolateAt(a, 4.01));
  CHECK_FALSE(interpolateAt(a, -0.01));
  const TimeSeries b{"b", "N", {0.5, 5.0}, {1.0, 1.0}};
  const TimeBase base = commonTimeBase(a, b, 0.5);
  CHECK(base.start == 0.5);
  CHECK(base.count == 8);  // 0.5 .. 4.0
  CHECK(base.end() == Approx(4.0));
  const TimeSeries r = resampleOnto(a, base);
  CHECK(r.value[0] == Approx(5.0));
  CHECK(r.value[2] == Approx(15.0));  // t = 1.5
  CHECK(r.value[5] == Approx(10.0));  // t = 3.0
  CHECK_THROWS_AS(resampleOnto(a, TimeBase{3.0, 1.0, 3}), Error);
  CHECK(shiftedInTime(a, 1.5).time[3] == 5.5);
  CHECK(commonTimeBase(a, TimeSeries{"c", "N", {5, 6}, {0, 0}}, 0.1).count == 0);
}
