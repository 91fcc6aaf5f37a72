#include "graintwin/compare/replicate_comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "graintwin/core/error.h"

namespace graintwin::compare {
namespace {

constexpr const char* kBelowPrefix = "pile_below.";

double meanOf(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// The mean of the quantity over the sides that have it (its uncertainty: the mean of the
// uncertainties given); nullopt when none has it.
template <typename Side>
std::optional<Quantity> meanQuantity(const std::vector<const Side*>& sides,
                                     std::optional<Quantity> Side::*field) {
  std::vector<double> values, uncertainties;
  for (const Side* s : sides)
    if (const auto& q = s->*field) {
      values.push_back(q->value);
      if (q->uncertainty) uncertainties.push_back(*q->uncertainty);
    }
  if (values.empty()) return std::nullopt;
  Quantity q{meanOf(values), std::nullopt};
  if (!uncertainties.empty()) q.uncertainty = meanOf(uncertainties);
  return q;
}

template <typename Side, typename T>
bool allHave(const std::vector<const Side*>& sides, std::optional<T> Side::*field) {
  return std::all_of(sides.begin(), sides.end(),
                     [&](const Side* s) { return (s->*field).has_value(); });
}

PileData meanPile(const std::vector<const PileData*>& piles, std::optional<ReplicateBand>& band) {
  PileData d;
  if (allHave(piles, &PileData::profile)) {
    std::vector<PileProfile> profiles;
    for (const PileData* p : piles) profiles.push_back(*p->profile);
    PileProfile mean;
    band = profileBand(profiles, mean);
    if (mean.size() >= 2) d.profile = mean;
  }
  for (auto field : {&PileData::pile_height, &PileData::base_diameter, &PileData::angle_left,
                     &PileData::angle_right, &PileData::bulk_density})
    d.*field = meanQuantity(piles, field);
  if (allHave(piles, &PileData::column_failed)) {
    size_t failed = 0;
    for (const PileData* p : piles) failed += *p->column_failed;
    d.column_failed = 2 * failed > piles.size();  // the majority's (the metric: each replicate's)
  }
  double u = 0;
  for (const PileData* p : piles) u += p->profile_height_uncertainty;
  d.profile_height_uncertainty = u / static_cast<double>(piles.size());
  return d;
}

HopperData meanHopper(const std::vector<const HopperData*>& hoppers, Comparison& c) {
  HopperData d = *hoppers[0];  // noise sigma and drop height: the rig's, the same in each
  if (allHave(hoppers, &HopperData::force_time)) {
    std::vector<TimeSeries> forces;
    for (const HopperData* h : hoppers) forces.push_back(*h->force_time);
    c.force_band = curveBand(forces);
    d.force_time = TimeSeries{forces[0].name, forces[0].unit, c.force_band->x, c.force_band->mean};
  }
  for (auto field :
       {&HopperData::arrival_time, &HopperData::discharged_mass, &HopperData::discharge_time,
        &HopperData::mass_flow_rate, &HopperData::drained_angle})
    d.*field = meanQuantity(hoppers, field);
  d.pile_below.reset();
  if (allHave(hoppers, &HopperData::pile_below)) {
    std::vector<const PileData*> below;
    for (const HopperData* h : hoppers) below.push_back(&*h->pile_below);
    d.pile_below = meanPile(below, c.pile_below_band);
  }
  return d;
}

// RMS over `x` of the band's standard deviation (points outside the band skipped).
double rmsSpread(const ReplicateBand& band, const std::vector<double>& x, double x_shift = 0) {
  double sum = 0;
  size_t n = 0;
  for (double at : x)
    if (const auto s = band.spreadAt(at - x_shift)) {
      sum += *s * *s;
      ++n;
    }
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

// The band's largest standard deviation over the common support: the maximum deviation is the
// largest of many pointwise differences, so it is weighed against the scatter where the
// replicates scatter most (the pointwise one where it happens to lie would understate it).
double largestSpread(const ReplicateBand& band, const ProfileAlignment& a) {
  double largest = 0;
  for (double x : a.x) largest = std::max(largest, band.spreadAt(x).value_or(0.0));
  return largest;
}

// The simulation's spread of a metric that is not the mean of its per-replicate values
// (profile RMSE and maximum deviation, force NRMSE); nullopt for the scalar metrics.
std::optional<double> curveSpread(const Metric& m, const Comparison& c) {
  const bool below = m.key.rfind(kBelowPrefix, 0) == 0;
  const std::string key = below ? m.key.substr(std::string(kBelowPrefix).size()) : m.key;
  const auto& band = below ? c.pile_below_band : c.pile_band;
  const auto& a = below ? c.pile_below : c.pile;
  if (key == "profile_rmse_mm" && band && a) return rmsSpread(*band, a->x);
  if (key == "profile_max_deviation_mm" && band && a) return largestSpread(*band, *a);
  if (key == "force_time_nrmse" && c.force_band && c.force) {
    const std::vector<double>& fe = c.force->experiment_aligned.value;
    const auto [lo, hi] = std::minmax_element(fe.begin(), fe.end());
    if (fe.empty() || !(*hi > *lo)) return 0.0;
    // t_experiment = t_simulation + shift: the band (simulation clock) read at t - shift.
    return rmsSpread(*c.force_band, c.force->experiment_aligned.time, c.force->shift) / (*hi - *lo);
  }
  return std::nullopt;
}

// The metric's per-replicate values, its spread and the verdict against both uncertainties.
void attachSpread(Metric& m, const std::vector<std::vector<Metric>>& per_replicate,
                  const Comparison& c) {
  std::vector<double> values, simulated;
  for (const std::vector<Metric>& metrics : per_replicate)
    for (const Metric& r : metrics)
      if (r.key == m.key) {
        values.push_back(r.value);
        if (r.simulation) simulated.push_back(*r.simulation);
      }
  if (values.size() < 2) return;
  const double u = m.uncertainty.value_or(0);
  ReplicateSpread s;
  if (const auto curve = curveSpread(m, c)) {
    s = combinedSpread(m.value, u, *curve, c.replicates);
  } else {
    s = replicateSpread(values, 0, u);
    m.value = s.mean;
    if (simulated.size() == values.size()) m.simulation = meanOf(simulated);
  }
  s.mean = meanOf(values);
  m.replicates = MetricReplicates{values, s};
  m.verdict = judgedVerdict(m);
}

// A tolerance inside the run-to-run scatter cannot be resolved by these replicates: said once
// per metric, with the figures (the verdict then judges against k u_c).
void warnUnresolved(const Metric& m, std::vector<std::string>& warnings) {
  if (!m.replicates || !m.tolerance) return;
  const ReplicateSpread& s = m.replicates->spread;
  if (s.expanded_uncertainty() <= *m.tolerance) return;
  const std::string unit = m.unit.empty() || m.unit == "-" ? "" : " " + m.unit;
  auto text = [&](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v * m.scale);
    return std::string(buf) + unit;
  };
  warnings.push_back(m.key + ": the simulation's scatter over " + std::to_string(s.replicates) +
                     " replicates (s = " + text(s.spread) +
                     ", k u_c = " + text(s.expanded_uncertainty()) + ") exceeds the tolerance (" +
                     text(*m.tolerance) +
                     "): this rig and replicate count cannot resolve it; judged against k u_c");
}

}  // namespace

Observables meanObservables(const std::vector<Observables>& replicates, Comparison& c) {
  if (replicates.empty()) throw Error("mean of no replicates", GT_CODE_LOCATION);
  Observables mean = replicates[0];
  std::vector<const PileData*> piles;
  std::vector<const HopperData*> hoppers;
  for (const Observables& r : replicates) {
    if (r.pile) piles.push_back(&*r.pile);
    if (r.hopper) hoppers.push_back(&*r.hopper);
  }
  if (piles.size() == replicates.size()) mean.pile = meanPile(piles, c.pile_band);
  if (hoppers.size() == replicates.size()) mean.hopper = meanHopper(hoppers, c);
  return mean;
}

Comparison compareReplicates(const Observables& experiment,
                             const std::vector<Observables>& replicates,
                             const CompareSettings& settings) {
  if (replicates.empty()) throw Error("comparison with no simulation replicate", GT_CODE_LOCATION);
  if (replicates.size() == 1) return compareObservables(experiment, replicates[0], settings);
  std::vector<std::vector<Metric>> per_replicate;
  for (const Observables& r : replicates) {
    Observables without_images = r;
    without_images.images = {};
    per_replicate.push_back(compareObservables(experiment, without_images, settings).metrics);
  }
  Comparison bands;
  const Observables mean = meanObservables(replicates, bands);
  Comparison c = compareObservables(experiment, mean, settings);
  c.replicates = replicates.size();
  c.pile_band = std::move(bands.pile_band);
  c.pile_below_band = std::move(bands.pile_below_band);
  c.force_band = std::move(bands.force_band);
  for (Metric& m : c.metrics) {
    attachSpread(m, per_replicate, c);
    warnUnresolved(m, c.warnings);
  }
  c.family = familyVerdict(c.metrics);
  return c;
}

}  // namespace graintwin::compare
