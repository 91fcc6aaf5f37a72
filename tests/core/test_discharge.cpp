// Event detection and discharge observables on synthetic signals with known answers.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "graintwin/core/discharge_analysis.h"
#include "graintwin/core/onset_detection.h"
#include "graintwin/core/signal_filters.h"

using namespace graintwin;
using namespace graintwin::signals;

namespace {

constexpr double g = 9.80665;

struct Hopper {
  double flow = 0.25;    // kg/s
  double mass = 2.0;     // kg
  double drop = 0.2;     // m
  double gate = 1.0;     // s
  double rate = 1000;    // Hz
  double duration = 12;  // s
  double tare = 3.2;     // N
  double noise = 0.05;   // N
  double drift = 0;      // N/s
  double spikes = 0;     // fraction of samples with a spike
  double fallTime() const { return std::sqrt(2 * drop / g); }
  double force(double t) const {
    const double s = t - gate, tf = fallTime();
    if (s < tf) return 0;
    if (s < mass / flow + tf) return flow * g * tf + flow * g * (s - tf);
    return mass * g;
  }
  TimeSeries signal(unsigned seed) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0, noise);
    std::uniform_real_distribution<double> u(0, 1);
    TimeSeries out;
    const int samples = int(duration * rate);
    for (int i = 0; i < samples; ++i) {
      const double t = i / rate;
      double f = tare + drift * t + force(t) + n(rng);
      if (u(rng) < spikes) f += (u(rng) < 0.5 ? -1 : 1) * 40 * noise;
      out.push(t, f);
    }
    return out;
  }
};

}  // namespace

TEST_CASE("running median removes an isolated spike and keeps a step in place", "[filters]") {
  std::vector<double> v(20, 0.0);
  for (size_t i = 10; i < 20; ++i) v[i] = 1;
  v[4] = 100;
  const auto m = runningMedian(v, 5);
  CHECK(m[4] == 0);
  CHECK(m[9] == 0);
  CHECK(m[10] == 1);
}

TEST_CASE("a line fit recovers slope and intercept", "[filters]") {
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(i * 0.1);
    y.push_back(2.5 - 0.75 * i * 0.1);
  }
  const auto fit = fitLine(x, y, 0, x.size());
  CHECK(fit.slope == Approx(-0.75));
  CHECK(fit.intercept == Approx(2.5));
  CHECK(fit.residual_rms == Approx(0).margin(1e-12));
}

TEST_CASE("resampling onto a uniform grid interpolates linearly", "[filters]") {
  TimeSeries s;
  s.push(0, 0);
  s.push(0.3, 3);
  s.push(1.0, 10);
  const auto u = resampleUniform(s, 0.25);
  REQUIRE(u.size() == 5);
  CHECK(u.value[1] == Approx(2.5));
  CHECK(u.value[2] == Approx(5.0));
  CHECK(u.time[4] == Approx(1.0));
}

// 20 dB SNR: the onset step is 10 times the noise sigma (power ratio 100).
TEST_CASE("onset error below 2 samples at 20 dB SNR, with drift and spikes", "[onset]") {
  const double dt = 1e-3, step = 1.0, sigma = step / 10.0;
  std::uniform_real_distribution<double> where(0.3, 0.7);
  double worst = 0;
  int covered = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    std::mt19937 rng(1000 + trial);
    std::normal_distribution<double> noise(0, sigma);
    std::uniform_real_distribution<double> u(0, 1);
    const double onset = where(rng);
    const double slope = trial % 2 ? 5.0 : 0.0;        // N/s after the step (a ramp, or flat)
    const double drift = trial % 3 == 0 ? 0.2 : -0.1;  // N/s baseline drift
    std::vector<double> v(1000);
    for (size_t i = 0; i < v.size(); ++i) {
      const double t = i * dt;
      v[i] = drift * t + noise(rng) + (t >= onset ? step + slope * (t - onset) : 0.0);
      if (u(rng) < 0.01) v[i] += 5 * step;  // spikes in 1 % of the samples
    }
    const auto o = detectOnset(v, 0.0, dt, 250, 250);
    REQUIRE(o.found);
    const double error = std::abs(o.time - onset);
    worst = std::max(worst, error / dt);
    if (error <= 2 * o.uncertainty) ++covered;
  }
  INFO("worst onset error " << worst << " samples");
  CHECK(worst < 2.0);
  CHECK(covered >= 0.9 * trials);  // the stated uncertainty is honest at about 2 sigma
}

TEST_CASE("no onset is reported for noise alone", "[onset]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 1);
  std::vector<double> v(5000);
  for (auto& x : v) x = noise(rng);
  CHECK_FALSE(detectOnset(v, 0.0, 1e-3, 500, 500).found);
}

TEST_CASE("a synthetic discharge gives arrival, mass, flow rate and discharge time",
          "[discharge]") {
  Hopper h;
  DischargeSettings settings;
  settings.gate_open_time = h.gate;
  settings.sample_interval = 1 / h.rate;
  const auto d = analyseDischarge(h.signal(11), settings);
  REQUIRE(d.arrival_valid);
  CHECK(std::abs(d.arrival_time - h.fallTime()) < 2 / h.rate);
  CHECK(d.tare_offset == Approx(h.tare).margin(0.01));
  REQUIRE(d.mass_valid);
  CHECK(d.discharged_mass == Approx(h.mass).epsilon(0.005));
  REQUIRE(d.flow_valid);
  CHECK(d.mass_flow_rate == Approx(h.flow).epsilon(0.01));
  CHECK(d.mass_flow_rate_stderr < 0.001);
  // Apparent mass F/g = W s from the first arrival: 5 % at 0.05 M / W, 95 % at 0.95 M / W.
  REQUIRE(d.discharge_time_valid);
  CHECK(d.discharge_time == Approx(0.9 * h.mass / h.flow).epsilon(0.01));
  CHECK(d.flow_fit_start == Approx(0.2 * h.mass / h.flow).epsilon(0.02));
  CHECK(d.force_time.time.front() == Approx(-h.gate));
  CHECK(d.warnings.empty());
}

TEST_CASE("the flow rate stays within 1 % with drift and spikes", "[discharge]") {
  Hopper h;
  h.drift = 0.002;
  h.spikes = 0.005;
  h.flow = 0.4;
  h.mass = 3.0;
  DischargeSettings settings;
  settings.gate_open_time = h.gate;
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto d = analyseDischarge(h.signal(seed), settings);
    REQUIRE(d.flow_valid);
    CHECK(d.mass_flow_rate == Approx(h.flow).epsilon(0.01));
    CHECK(std::abs(d.arrival_time - h.fallTime()) < 2 / h.rate);
  }
}

TEST_CASE("without a gate time the origin is estimated and the arrival not claimed",
          "[discharge]") {
  Hopper h;
  DischargeSettings settings;
  settings.drop_height = h.drop;
  const auto d = analyseDischarge(h.signal(5), settings);
  CHECK_FALSE(d.arrival_valid);
  CHECK(d.gate_open_time == Approx(h.gate).margin(2e-3));
  CHECK(d.mass_flow_rate == Approx(h.flow).epsilon(0.01));
  CHECK_FALSE(d.warnings.empty());
}

TEST_CASE("a recording that ends before settling is flagged", "[discharge]") {
  Hopper h;
  h.duration = 6;  // the hopper empties at 9 s
  DischargeSettings settings;
  settings.gate_open_time = h.gate;
  const auto d = analyseDischarge(h.signal(9), settings);
  bool flagged = false;
  for (const auto& w : d.warnings) flagged = flagged || w.find("not settled") != std::string::npos;
  CHECK(flagged);
}
