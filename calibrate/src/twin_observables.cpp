#include "graintwin/calibrate/twin_observables.h"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "graintwin/core/error.h"

namespace graintwin::calibrate {

namespace {

using nlohmann::json;

bool isNumber(const json& j, const char* key) { return j.contains(key) && j[key].is_number(); }

// The measurement uncertainty of the difference in the quantity's unit: both sides' own
// (the recording's vision or load cell, the rendered simulation's vision) combined. Older
// metrics.json without the sides' uncertainties: an absolute metric's uncertainty as it is; a
// relative one's (in %) is taken relative to the recording's value.
double quantityUncertainty(const json& m, double experiment) {
  if (isNumber(m, "experiment_uncertainty") || isNumber(m, "simulation_uncertainty"))
    return std::hypot(isNumber(m, "experiment_uncertainty") ? m["experiment_uncertainty"].get<double>() : 0,
                      isNumber(m, "simulation_uncertainty") ? m["simulation_uncertainty"].get<double>() : 0);
  if (!isNumber(m, "uncertainty")) return 0;
  const double u = m["uncertainty"].get<double>();
  if (m.value("unit", "") == "%") return u / 100.0 * std::abs(experiment);
  return u;
}

}  // namespace

RecordingResult readTwinObservables(const std::string& path, const std::string& recording) {
  std::ifstream in(path);
  if (!in) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "no twin metrics.json here");
  RecordingResult r;
  r.recording = recording;
  try {
    const json j = json::parse(in);
    if (!j.at("metrics").is_object())
      GT_INPUT_ERROR((InputLocation{path, 0, 0, "metrics"}), "not a twin metrics.json: "
                                                             "'metrics' is not a table");
    for (const auto& [key, m] : j.at("metrics").items()) {
      ObservableValue v;
      if (isNumber(m, "simulation") && isNumber(m, "experiment")) {
        v.simulation = m["simulation"].get<double>();
        v.experiment = m["experiment"].get<double>();
        v.unit = m.value("quantity_unit", m.value("unit", ""));
        v.uncertainty = quantityUncertainty(m, v.experiment);
      } else {
        continue;  // a distance between the sides, or not computed for this recording
      }
      if (v.unit == "-" && v.uncertainty == 0) v.uncertainty = 0.5;  // a 0/1 verdict
      r.values[key] = v;
    }
  } catch (const json::exception& e) {
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), std::string("not a twin metrics.json: ") + e.what());
  }
  return r;
}

}  // namespace graintwin::calibrate
