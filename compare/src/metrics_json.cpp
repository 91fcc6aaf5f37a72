#include "graintwin/compare/metrics_json.h"

#include <cmath>

#include "graintwin/core/atomic_file.h"

namespace graintwin::compare {
namespace {

using nlohmann::json;

// Non-finite numbers (an infinite SNR of a noise-free signal) as null: JSON has no infinity.
json finite(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json optionalScaled(const std::optional<double>& v, double scale) {
  return v ? finite(*v * scale) : json(nullptr);
}

json shiftJson(const ShiftEstimate& s) {
  return {{"method", s.method},
          {"valid", s.valid},
          {"shift_s", finite(s.shift)},
          {"uncertainty_s", finite(s.uncertainty)},
          {"conditioning", finite(s.conditioning)},
          {"peak_correlation", finite(s.peak_correlation)},
          {"note", s.note}};
}

json anchorsJson(const PlatformAnchors& a) {
  return {{"arrival_found", a.arrival_found},
          {"arrival_time_s", finite(a.arrival_time)},
          {"arrival_uncertainty_s", finite(a.arrival_uncertainty)},
          {"noise_sigma_N", finite(a.noise_sigma)},
          {"baseline_level_N", finite(a.baseline_level)},
          {"onset_snr", finite(a.onset_snr)},
          {"steady_found", a.steady_found},
          {"steady_slope_N_s", finite(a.steady_slope)},
          {"steady_slope_stderr_N_s", finite(a.steady_slope_stderr)},
          {"steady_window_s", {finite(a.steady_start), finite(a.steady_end)}},
          {"step_height_N", finite(a.step_height)},
          {"zero_crossing_time_s", finite(a.zero_crossing_time)},
          {"implied_fall_time_s", finite(a.implied_fall_time)},
          {"final_force_N", finite(a.final_force)}};
}

// A parameter named once is a string; one named several times (each --set override) an array
// of its values in order.
void addParameter(json& params, const std::string& key, const std::string& value) {
  if (!params.contains(key)) {
    params[key] = value;
    return;
  }
  if (!params[key].is_array()) params[key] = json::array({params[key]});
  params[key].push_back(value);
}

json provenanceJson(const Observables& o) {
  json hashes = json::object(), params = json::object();
  for (const auto& [k, v] : o.provenance.hashes) hashes[k] = v;
  for (const auto& [k, v] : o.provenance.parameters) addParameter(params, k, v);
  json j = {{"label", o.label},          {"source", o.provenance.source},
            {"kind", o.provenance.kind}, {"version", o.provenance.version},
            {"sha256", hashes},          {"parameters", params}};
  if (!o.provenance.segmentation.empty())
    j["segmentation"] = {{"method", o.provenance.segmentation},
                         {"reason", o.provenance.segmentation_reason}};
  return j;
}

json metricsObject(const std::vector<Metric>& metrics) {
  json j = json::object();
  for (const Metric& m : metrics) j[m.key] = metricJson(m);
  return j;
}

json replicatesJson(const Metric& m) {
  if (!m.replicates) return nullptr;
  const ReplicateSpread& s = m.replicates->spread;
  json values = json::array();
  for (double v : m.replicates->values) values.push_back(finite(v * m.scale));
  return {{"n", s.replicates},
          {"values", values},
          {"mean", finite(s.mean * m.scale)},
          {"spread", finite(s.spread * m.scale)},
          {"measurement_uncertainty", finite(s.measurement_uncertainty * m.scale)},
          {"combined_uncertainty", finite(s.combined_uncertainty * m.scale)},
          {"degrees_of_freedom", finite(s.degrees_of_freedom)},
          {"coverage_factor", finite(s.coverage_factor)},
          {"normalised_difference", finite(s.normalised_residual)}};
}

// A side's drum surface and angles (mm, deg), or null.
json drumJson(const std::optional<DrumData>& d) {
  if (!d) return nullptr;
  json x = json::array(), h = json::array();
  for (size_t k = 0; k < d->surface_x.size(); ++k) {
    x.push_back(finite(d->surface_x[k] * 1e3));
    h.push_back(finite(d->surface_h[k] * 1e3));
  }
  const double deg = 180 / 3.14159265358979323846;
  return {{"surface_x_mm", x},
          {"surface_h_mm", h},
          {"dynamic_angle_deg", optionalScaled(d->dynamic_angle, deg)},
          {"angle_upper_third_deg", optionalScaled(d->angle_upper, deg)},
          {"angle_lower_third_deg", optionalScaled(d->angle_lower, deg)},
          {"occupied_fraction", optionalScaled(d->occupied_fraction, 1)}};
}

}  // namespace

json metricJson(const Metric& m) {
  const std::optional<double> threshold = verdictThreshold(m);
  return {{"label", m.label},
          {"unit", m.unit},
          {"value", finite(m.value * m.scale)},
          {"uncertainty", optionalScaled(m.uncertainty, m.scale)},
          {"experiment", optionalScaled(m.experiment, m.quantity_scale)},
          {"simulation", optionalScaled(m.simulation, m.quantity_scale)},
          {"experiment_uncertainty", optionalScaled(m.experiment_uncertainty, m.quantity_scale)},
          {"simulation_uncertainty", optionalScaled(m.simulation_uncertainty, m.quantity_scale)},
          {"quantity_unit", m.quantity_unit},
          {"tolerance", optionalScaled(m.tolerance, m.scale)},
          {"verdict_threshold", optionalScaled(threshold, m.scale)},
          {"verdict", verdictName(m.verdict)},
          {"replicates", replicatesJson(m)},
          {"note", m.note}};
}

json forceAlignmentJson(const ForceAlignment& a) {
  return {{"chosen", a.chosen},
          {"shift_s", finite(a.shift)},
          {"shift_uncertainty_s", finite(a.shift_uncertainty)},
          {"estimates", {shiftJson(a.onset), shiftJson(a.cross_correlation), shiftJson(a.anchor)}},
          {"anchors",
           {{"experiment", anchorsJson(a.experiment)}, {"simulation", anchorsJson(a.simulation)}}},
          {"window_s", {finite(a.base.start), finite(a.base.end())}},
          {"sample_interval_s", finite(a.base.interval)},
          {"samples", a.base.count},
          {"warnings", a.warnings}};
}

json profileJson(const PileProfile& p) {
  json x = json::array(), h = json::array();
  for (size_t i = 0; i < p.size(); ++i) {
    x.push_back(finite(p.x[i] * 1e3));
    h.push_back(finite(p.h[i] * 1e3));
  }
  return {{"x_mm", x}, {"h_mm", h}};
}

json seriesJson(const TimeSeries& s) {
  json t = json::array(), v = json::array();
  for (size_t i = 0; i < s.size(); ++i) {
    t.push_back(finite(s.time[i]));
    v.push_back(finite(s.value[i]));
  }
  return {{"time_s", t}, {"value_N", v}};
}

// The compared curves of both sides, for overlays by other reports (calibration's before and
// after): each pile profile centred on its axis, the platform force on the aligned window.
json curvesJson(const Comparison& c) {
  json j = json::object();
  for (const auto& [key, p] : {std::pair{"pile", &c.pile}, std::pair{"pile_below", &c.pile_below}})
    if (*p && (*p)->valid)
      j[key] = {{"experiment", profileJson((*p)->experiment_centred)},
                {"simulation", profileJson((*p)->simulation_centred)}};
  if (c.force)
    j["force_time"] = {{"experiment", seriesJson(c.force->experiment_aligned)},
                       {"simulation", seriesJson(c.force->simulation_aligned)}};
  return j;
}

json familyJson(const FamilyVerdict& f) {
  json bounds = json::object();
  for (const FamilyBound& b : f.bounds)
    bounds[b.key] = {{"coverage_factor", finite(b.coverage_factor)},
                     {"threshold", finite(b.threshold)},
                     {"within", b.within}};
  return {{"rule", "Sidak: each judged metric at level^(1/M), k = t_q(nu), q = (1 + level^(1/M)) / 2"},
          {"level", f.level},
          {"judged", f.judged},
          {"per_metric_level", finite(f.per_metric_level)},
          {"passed", f.passed},
          {"outside", f.outside},
          {"within_family_only", f.within_family_only},
          {"bounds", bounds}};
}

json metricsJson(const Comparison& c) {
  json j;
  j["schema"] = kMetricsSchema;
  j["schema_version"] = kMetricsSchemaVersion;
  j["graintwin_version"] = GRAINTWIN_VERSION;
  j["created_utc"] = c.created_utc;
  j["title"] = c.title;
  j["passed"] = c.passed();
  j["counts"] = {{"pass", c.count(Verdict::pass)},
                 {"fail", c.count(Verdict::fail)},
                 {"not_judged", c.count(Verdict::not_judged)}};
  j["simulation_replicates"] = c.replicates;
  j["family_verdict"] = c.family ? familyJson(*c.family) : json(nullptr);
  j["metrics"] = metricsObject(c.metrics);
  j["metric_order"] = json::array();  // the objects' keys are sorted; this is the report's order
  for (const Metric& m : c.metrics) j["metric_order"].push_back(m.key);
  j["vision_method_error"] = metricsObject(c.vision_error);
  j["alignment"] = json::object();
  if (c.force) j["alignment"]["force_time"] = forceAlignmentJson(*c.force);
  for (const auto& [key, p] : {std::pair{"pile", &c.pile}, std::pair{"pile_below", &c.pile_below}})
    if (*p)
      j["alignment"][key] = {{"method", "pile axis (silhouette centre of mass)"},
                             {"experiment_axis_mm", (*p)->experiment_axis * 1e3},
                             {"simulation_axis_mm", (*p)->simulation_axis * 1e3},
                             {"common_support_points", (*p)->x.size()}};
  if (c.experiment.drum || c.simulation.drum)
    j["drum"] = {{"experiment", drumJson(c.experiment.drum)},
                 {"simulation", drumJson(c.simulation.drum)},
                 {"simulation_particles",
                  c.simulation_rendered ? drumJson(c.simulation_rendered->drum) : json(nullptr)}};
  j["tolerances"] = json::object();
  for (const auto& [key, value] : toleranceValues(c.tolerances)) j["tolerances"][key] = value;
  j["experiment"] = provenanceJson(c.experiment);
  j["simulation"] = provenanceJson(c.simulation);
  if (c.simulation_rendered) j["simulation_rendered"] = provenanceJson(*c.simulation_rendered);
  j["warnings"] = c.warnings;
  j["curves"] = curvesJson(c);
  return j;
}

void writeMetricsJson(const Comparison& c, const std::string& path) {
  writeFileAtomically(path, metricsJson(c).dump(2) + "\n");
}

}  // namespace graintwin::compare
