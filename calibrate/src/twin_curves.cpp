#include "graintwin/calibrate/twin_curves.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "graintwin/core/error.h"

namespace graintwin::calibrate {

namespace {

using json = nlohmann::json;

std::vector<double> numbers(const json& j, const char* key, double scale, const std::string& path) {
  if (!j.contains(key) || !j[key].is_array())
    GT_INPUT_ERROR((InputLocation{path, 0, 0, std::string("curves.") + key}), "expected an array");
  std::vector<double> v;
  for (const auto& x : j[key]) v.push_back(x.is_number() ? x.get<double>() * scale : NAN);
  return v;
}

std::optional<PileProfile> profileOf(const json& j, const std::string& path) {
  PileProfile p;
  p.x = numbers(j, "x_mm", 1e-3, path);
  p.h = numbers(j, "h_mm", 1e-3, path);
  if (p.x.size() != p.h.size())
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "curves"}), "x_mm and h_mm differ in length");
  return p;
}

std::optional<TimeSeries> seriesOf(const json& j, const std::string& path) {
  TimeSeries s;
  s.name = "platform force";
  s.unit = "N";
  s.time = numbers(j, "time_s", 1, path);
  s.value = numbers(j, "value_N", 1, path);
  if (s.time.size() != s.value.size())
    GT_INPUT_ERROR((InputLocation{path, 0, 0, "curves"}), "time_s and value_N differ in length");
  return s;
}

}  // namespace

TwinCurves readTwinCurves(const std::string& path) {
  std::ifstream in(path);
  if (!in) GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), "no twin metrics.json here");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    GT_INPUT_ERROR((InputLocation{path, 0, 0, ""}), std::string("not JSON: ") + e.what());
  }
  TwinCurves c;
  if (!j.contains("curves") || !j["curves"].is_object()) return c;
  const json& curves = j["curves"];
  if (curves.contains("pile")) {
    c.experiment_profile = profileOf(curves["pile"].at("experiment"), path);
    c.simulation_profile = profileOf(curves["pile"].at("simulation"), path);
  }
  if (curves.contains("force_time")) {
    c.experiment_force = seriesOf(curves["force_time"].at("experiment"), path);
    c.simulation_force = seriesOf(curves["force_time"].at("simulation"), path);
  }
  return c;
}

}  // namespace graintwin::calibrate
