// The comparison metrics (docs/compare.md gives each definition): simulation minus experiment,
// in SI, with the uncertainty propagated from the measurement uncertainties where known, and a
// verdict against the tolerances.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graintwin/compare/force_alignment.h"
#include "graintwin/compare/observables.h"
#include "graintwin/compare/profile_alignment.h"
#include "graintwin/compare/replicate_spread.h"
#include "graintwin/compare/tolerances.h"

namespace graintwin::compare {

enum class Verdict { pass, fail, not_judged };
const char* verdictName(Verdict v);  // "pass", "fail", "not judged"

// A metric over N >= 2 simulation replicates (seeds; compareReplicates in
// replicate_comparison.h): the metric against each replicate and the spread of `value`.
struct MetricReplicates {
  std::vector<double> values;  // SI, the metric against each replicate's simulation, seed order
  ReplicateSpread spread;      // SI: spread.spread is the simulation's scatter of the metric,
                               //   spread.residual the metric's value, spread.mean the mean of
                               //   `values`, u_c and k as documented in replicate_spread.h
};

struct Metric {
  std::string key;    // metrics.json key, e.g. "profile_rmse_mm", "angle_left_difference_deg"
  std::string label;  // human text for the report
  std::string unit;   // display unit of the JSON and report: "mm", "deg", "%", "s", "-"
  double scale = 1;   // display value = SI value * scale (1000 for mm, 100 for %, 180/pi ...)
  double value = 0;   // SI (m, rad, s, or - for relative errors), signed where it has a sign
  std::optional<double> uncertainty;  // SI, one standard uncertainty of `value`
  std::optional<double> experiment;   // SI, the experiment's value compared (when scalar)
  std::optional<double> simulation;   // SI, the simulation's value compared (when scalar)
  std::string quantity_unit;          // display unit of experiment/simulation ("mm", "kg/s")
  double quantity_scale = 1;          // display = SI * quantity_scale for experiment/simulation
  std::optional<double> tolerance;    // SI, |value| <= tolerance passes
  Verdict verdict = Verdict::not_judged;
  std::string note;                            // the definition, or why it was not judged
  std::optional<MetricReplicates> replicates;  // with N >= 2 simulation replicates
  std::optional<double> experiment_uncertainty;  // SI, one standard uncertainty of `experiment`
  std::optional<double> simulation_uncertainty;  // SI, one standard uncertainty of `simulation`
};

// What |value| is judged against (SI): the tolerance; with replicates the larger of the
// tolerance and k u_c (a difference inside the run-to-run scatter is not a failure).
// nullopt: not judged (no tolerance).
std::optional<double> verdictThreshold(const Metric& m);
// pass when |value| <= verdictThreshold, fail above it, not judged without a tolerance.
Verdict judgedVerdict(const Metric& m);

// Profile RMSE and maximum |deviation| over the common support (m). Uncertainty: the two
// sides' per-sample height uncertainties in quadrature (RMSE of noise-free profiles would be
// biased up by it; reported, not subtracted).
Metric profileRmse(const ProfileAlignment& a, double u_exp, double u_sim, double tolerance);
Metric profileMaxDeviation(const ProfileAlignment& a, double u_exp, double u_sim, double tolerance);

// sim - exp of a scalar; absolute (tolerance in the value's unit) or relative to exp
// ((sim - exp) / exp, tolerance as a fraction). Uncertainties in quadrature (relative:
// first-order propagation). nullopt when either side lacks the quantity.
std::optional<Metric> absoluteDifference(const std::string& key, const std::string& label,
                                         const std::optional<Quantity>& experiment,
                                         const std::optional<Quantity>& simulation,
                                         const std::string& unit, double scale, double tolerance);
std::optional<Metric> relativeDifference(const std::string& key, const std::string& label,
                                         const std::optional<Quantity>& experiment,
                                         const std::optional<Quantity>& simulation,
                                         const std::string& quantity_unit, double quantity_scale,
                                         double tolerance);

// Force-time NRMSE over the aligned window: sqrt(mean (F_sim - F_exp)^2) / (max F_exp -
// min F_exp) on the common base. Uncertainty from the experiment's noise sigma when known:
// sigma / range / sqrt(2 N) (standard error of an RMS). The shift's own uncertainty is not
// propagated (to first order it does not change an RMS at its minimum).
Metric forceNrmse(const ForceAlignment& alignment, std::optional<double> noise_sigma,
                  double tolerance);

// Every metric both sides allow, in the report's order: pile (profile RMSE, max deviation,
// angle left/right, pile height, bulk density, column collapse), hopper (force NRMSE, mass flow
// rate, discharge time, discharged mass, arrival offset, drained angle), pile below the hopper.
// Each key is prefixed by its group where two groups share a name ("pile_below." for the
// hopper's pile).
std::vector<Metric> computeMetrics(const Observables& experiment, const Observables& simulation,
                                   const std::optional<ProfileAlignment>& pile,
                                   const std::optional<ProfileAlignment>& pile_below,
                                   const std::optional<ForceAlignment>& force,
                                   const Tolerances& tolerances);

}  // namespace graintwin::compare
