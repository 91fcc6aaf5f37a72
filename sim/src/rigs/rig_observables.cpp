#include "graintwin/sim/rigs/rig_observables.h"

#include <cmath>
#include <sstream>

#include "../output/h5_util.h"
#include "graintwin/core/error.h"

namespace graintwin::sim::rigs {

namespace {

constexpr double kToMm = 1e3;

std::vector<double> inMm(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v) out.push_back(std::isnan(x) ? x : std::round(x * kToMm * 1e3) / 1e3);
  return out;
}

}  // namespace

nlohmann::json observablesJson(const RigObservables& o) {
  nlohmann::json j = o.extra;
  for (const RigScalar& s : o.scalars) j[s.key] = s.value;
  for (const auto& [name, p] : o.profiles) {
    nlohmann::json x = nlohmann::json::array(), h = nlohmann::json::array();
    for (double v : inMm(p.x)) x.push_back(v);
    for (double v : inMm(p.h))
      h.push_back(std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v));
    j[name] = {{"x_mm", x}, {"h_mm", h}};
  }
  j["warnings"] = o.warnings;
  return j;
}

void writeObservablesH5(const std::string& path, const RigObservables& o) {
  const h5::ObservablesFile out = h5::openObservables(path);
  const h5::Handle& obs = out.group;
  for (const RigScalar& s : o.scalars) h5::writeScalar(obs, s.key, s.value, s.unit);
  for (const TimeSeries& t : o.series) {
    h5::Handle g = h5::createGroup(obs, t.name, "/observables/" + t.name);
    h5::writeAttr(g, "kind", std::string("time_series"));
    h5::writeDoubles(g, "time", t.time, "s");
    h5::writeDoubles(g, "value", t.value, t.unit);
  }
  for (const auto& [name, p] : o.profiles) {
    h5::Handle g = h5::createGroup(obs, name, "/observables/" + name);
    h5::writeAttr(g, "kind", std::string("profile"));
    h5::writeDoubles(g, "x", inMm(p.x), "mm");
    h5::writeDoubles(g, "h", inMm(p.h), "mm");
  }
}

std::string observablesText(const RigObservables& o) {
  std::ostringstream s;
  s.precision(4);
  for (const RigScalar& v : o.scalars)
    if (v.shown) s << "  " << v.key << " = " << v.value << "\n";
  for (const auto& w : o.warnings) s << "  warning: " << w << "\n";
  return s.str();
}

}  // namespace graintwin::sim::rigs
