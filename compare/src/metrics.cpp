#include "graintwin/compare/metrics.h"

#include <algorithm>
#include <cmath>

#include "graintwin/compare/drum_metrics.h"
#include "graintwin/core/units.h"

namespace graintwin::compare {
namespace {

constexpr double kMm = 1 / units::mm;
constexpr double kDeg = 1 / units::deg;

void judge(Metric& m) {
  m.verdict = judgedVerdict(m);
}

// The fields every metric sets, in one aggregate (also avoids a GCC 12 -Wrestrict false
// positive on assigning short literals member by member).
Metric makeMetric(const std::string& key, const std::string& label, const std::string& unit,
                  double scale, const std::string& quantity_unit, double quantity_scale,
                  double tolerance) {
  return Metric{
      key,          label,        unit,          scale,          0,         std::nullopt,
      std::nullopt, std::nullopt, quantity_unit, quantity_scale, tolerance, Verdict::not_judged,
      "",           std::nullopt, std::nullopt, std::nullopt};
}

Metric profileBase(const std::string& key, const std::string& label, double u_exp, double u_sim,
                   double tolerance) {
  Metric m = makeMetric(key, label, "mm", kMm, "mm", kMm, tolerance);
  if (u_exp > 0 || u_sim > 0) m.uncertainty = std::hypot(u_exp, u_sim);
  return m;
}

void add(std::vector<Metric>& out, std::optional<Metric> m, const std::string& prefix = "") {
  if (!m) return;
  m->key = prefix + m->key;
  out.push_back(std::move(*m));
}

// 1 when one side's column collapsed and the other's did not, 0 when they agree; must be 0.
std::optional<Metric> columnFailedMismatch(std::optional<bool> e, std::optional<bool> s) {
  if (!e || !s) return std::nullopt;
  Metric m = makeMetric("column_failed_mismatch", "column collapse (1 = the sides disagree)", "-",
                        1, "-", 1, 0.0);
  m.value = *e != *s ? 1.0 : 0.0;
  m.experiment = *e ? 1.0 : 0.0;
  m.simulation = *s ? 1.0 : 0.0;
  m.note = "column_failed (pile height < 90 % of the fill height): 1 = failed";
  judge(m);
  return m;
}

void pileMetrics(std::vector<Metric>& out, const PileData& e, const PileData& s,
                 const std::optional<ProfileAlignment>& a, const Tolerances& t,
                 const std::string& prefix) {
  if (a && a->valid) {
    const double ue = e.profile_height_uncertainty, us = s.profile_height_uncertainty;
    add(out, profileRmse(*a, ue, us, t.profile_rmse), prefix);
    add(out, profileMaxDeviation(*a, ue, us, t.profile_max_deviation), prefix);
  }
  add(out,
      absoluteDifference("angle_left_difference_deg", "left flank angle difference", e.angle_left,
                         s.angle_left, "deg", kDeg, t.angle),
      prefix);
  add(out,
      absoluteDifference("angle_right_difference_deg", "right flank angle difference",
                         e.angle_right, s.angle_right, "deg", kDeg, t.angle),
      prefix);
  add(out,
      relativeDifference("pile_height_error_rel", "pile height relative difference", e.pile_height,
                         s.pile_height, "mm", kMm, t.pile_height_rel),
      prefix);
  add(out,
      relativeDifference("bulk_density_error_rel", "bulk density relative error", e.bulk_density,
                         s.bulk_density, "kg/m^3", 1, t.bulk_density_rel),
      prefix);
  add(out, columnFailedMismatch(e.column_failed, s.column_failed), prefix);
}

void hopperMetrics(std::vector<Metric>& out, const HopperData& e, const HopperData& s,
                   const std::optional<ForceAlignment>& force, const Tolerances& t) {
  if (force && force->base.count >= 2)
    out.push_back(forceNrmse(*force, e.force_noise_sigma, t.force_nrmse));
  add(out, relativeDifference("mass_flow_rate_error_rel", "mass flow rate relative error",
                              e.mass_flow_rate, s.mass_flow_rate, "kg/s", 1, t.mass_flow_rate_rel));
  add(out, relativeDifference("discharge_time_error_rel", "discharge time relative error",
                              e.discharge_time, s.discharge_time, "s", 1, t.discharge_time_rel));
  add(out,
      relativeDifference("discharged_mass_error_rel", "discharged mass relative error",
                         e.discharged_mass, s.discharged_mass, "kg", 1, t.discharged_mass_rel));
  add(out, absoluteDifference("arrival_time_offset_s",
                              "arrival time offset (each after its own gate opening)",
                              e.arrival_time, s.arrival_time, "s", 1, t.arrival_time));
  add(out, absoluteDifference("drained_angle_difference_deg", "drained angle difference",
                              e.drained_angle, s.drained_angle, "deg", kDeg, t.angle));
}

}  // namespace

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::pass:
      return "pass";
    case Verdict::fail:
      return "fail";
    default:
      return "not judged";
  }
}

std::optional<double> verdictThreshold(const Metric& m) {
  if (!m.tolerance) return std::nullopt;
  if (!m.replicates) return *m.tolerance;
  return std::max(*m.tolerance, m.replicates->spread.expanded_uncertainty());
}

Verdict judgedVerdict(const Metric& m) {
  const std::optional<double> threshold = verdictThreshold(m);
  if (!threshold) return Verdict::not_judged;
  return std::abs(m.value) <= *threshold ? Verdict::pass : Verdict::fail;
}

Metric profileRmse(const ProfileAlignment& a, double u_exp, double u_sim, double tolerance) {
  Metric m = profileBase("profile_rmse_mm", "profile RMSE over the common support", u_exp, u_sim,
                         tolerance);
  double sum = 0;
  for (size_t i = 0; i < a.x.size(); ++i) sum += std::pow(a.h_simulation[i] - a.h_experiment[i], 2);
  m.value = a.x.empty() ? 0 : std::sqrt(sum / static_cast<double>(a.x.size()));
  m.note = "sqrt(mean (h_sim - h_exp)^2) over " + std::to_string(a.x.size()) +
           " points of the experiment's grid, both centred on their pile axes";
  judge(m);
  return m;
}

Metric profileMaxDeviation(const ProfileAlignment& a, double u_exp, double u_sim,
                           double tolerance) {
  Metric m =
      profileBase("profile_max_deviation_mm", "profile maximum deviation", u_exp, u_sim, tolerance);
  for (size_t i = 0; i < a.x.size(); ++i) {
    const double d = a.h_simulation[i] - a.h_experiment[i];
    if (std::abs(d) > std::abs(m.value)) m.value = d;
  }
  m.note = "signed h_sim - h_exp where |h_sim - h_exp| is largest over the common support";
  judge(m);
  return m;
}

std::optional<Metric> absoluteDifference(const std::string& key, const std::string& label,
                                         const std::optional<Quantity>& e,
                                         const std::optional<Quantity>& s, const std::string& unit,
                                         double scale, double tolerance) {
  if (!e || !s) return std::nullopt;
  Metric m = makeMetric(key, label, unit, scale, unit, scale, tolerance);
  m.value = s->value - e->value;
  m.experiment = e->value;
  m.simulation = s->value;
  m.experiment_uncertainty = e->uncertainty;
  m.simulation_uncertainty = s->uncertainty;
  if (e->uncertainty || s->uncertainty)
    m.uncertainty = std::hypot(e->uncertainty.value_or(0), s->uncertainty.value_or(0));
  m.note = "simulation - experiment";
  judge(m);
  return m;
}

std::optional<Metric> relativeDifference(const std::string& key, const std::string& label,
                                         const std::optional<Quantity>& e,
                                         const std::optional<Quantity>& s,
                                         const std::string& quantity_unit, double quantity_scale,
                                         double tolerance) {
  if (!e || !s) return std::nullopt;
  Metric m = makeMetric(key, label, "%", 100, quantity_unit, quantity_scale, tolerance);
  m.experiment = e->value;
  m.simulation = s->value;
  m.experiment_uncertainty = e->uncertainty;
  m.simulation_uncertainty = s->uncertainty;
  if (e->value == 0) {
    m.note = "the experiment's value is 0: no relative error";
    return m;
  }
  m.value = (s->value - e->value) / e->value;
  // d/ds = 1/e, d/de = -s/e^2
  if (e->uncertainty || s->uncertainty)
    m.uncertainty = std::hypot(s->uncertainty.value_or(0) / e->value,
                               s->value * e->uncertainty.value_or(0) / (e->value * e->value));
  m.note = "(simulation - experiment) / experiment";
  judge(m);
  return m;
}

Metric forceNrmse(const ForceAlignment& a, std::optional<double> noise_sigma, double tolerance) {
  Metric m = makeMetric("force_time_nrmse", "force-time NRMSE over the aligned window", "%", 100,
                        "", 1, tolerance);
  const std::vector<double>& fe = a.experiment_aligned.value;
  const std::vector<double>& fs = a.simulation_aligned.value;
  const auto [lo, hi] = std::minmax_element(fe.begin(), fe.end());
  const double range = fe.empty() ? 0 : *hi - *lo;
  double sum = 0;
  for (size_t k = 0; k < fe.size(); ++k) sum += (fs[k] - fe[k]) * (fs[k] - fe[k]);
  const double n = static_cast<double>(fe.size());
  m.note = "sqrt(mean (F_sim - F_exp)^2) / (max F_exp - min F_exp) over " +
           std::to_string(fe.size()) + " samples of the common time base";
  if (!(range > 0) || fe.empty()) {
    m.note = "the experiment's force has no range over the aligned window";
    return m;
  }
  m.value = std::sqrt(sum / n) / range;
  if (noise_sigma && *noise_sigma > 0) m.uncertainty = *noise_sigma / range / std::sqrt(2 * n);
  judge(m);
  return m;
}

std::vector<Metric> computeMetrics(const Observables& e, const Observables& s,
                                   const std::optional<ProfileAlignment>& pile,
                                   const std::optional<ProfileAlignment>& pile_below,
                                   const std::optional<ForceAlignment>& force,
                                   const Tolerances& t) {
  std::vector<Metric> out;
  if (e.pile && s.pile) pileMetrics(out, *e.pile, *s.pile, pile, t, "");
  if (e.hopper && s.hopper) {
    hopperMetrics(out, *e.hopper, *s.hopper, force, t);
    if (e.hopper->pile_below && s.hopper->pile_below)
      pileMetrics(out, *e.hopper->pile_below, *s.hopper->pile_below, pile_below, t, "pile_below.");
  }
  if (e.drum && s.drum) appendDrumMetrics(out, *e.drum, *s.drum, t);
  return out;
}

}  // namespace graintwin::compare
