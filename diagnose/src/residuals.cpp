#include "graintwin/diagnose/residuals.h"

#include <cmath>
#include <set>

namespace graintwin::diagnose {

std::vector<Residual> normalisedResiduals(const std::vector<calibrate::Target>& targets,
                                          const std::vector<std::string>& names,
                                          const std::vector<calibrate::RecordingResult>& twins) {
  std::vector<Residual> out;
  for (const auto& t : targets)
    for (size_t k = 0; k < names.size() && k < twins.size(); ++k) {
      const std::string prefix = names[k] + ".";
      if (t.name.rfind(prefix, 0) != 0) continue;
      const std::string key = t.name.substr(prefix.size());
      const auto it = twins[k].values.find(key);
      if (it == twins[k].values.end()) continue;
      const auto& v = it->second;
      const double sigma = std::hypot(v.uncertainty, t.scatterSd);
      if (!(sigma > 0) || !std::isfinite(v.simulation) || !std::isfinite(v.experiment)) continue;
      out.push_back({names[k], key, v.unit, v.simulation, v.experiment, sigma,
                     (v.simulation - v.experiment) / sigma});
    }
  return out;
}

double gap(const std::vector<Residual>& residuals) {
  double s = 0;
  for (const auto& r : residuals) s += r.z * r.z;
  return s;
}

namespace {

std::set<std::string> namesOf(const std::vector<Residual>& r) {
  std::set<std::string> s;
  for (const auto& x : r) s.insert(x.recording + "." + x.observable);
  return s;
}

void keepOnly(std::vector<Residual>& r, const std::set<std::string>& names) {
  std::vector<Residual> kept;
  for (const auto& x : r)
    if (names.count(x.recording + "." + x.observable)) kept.push_back(x);
  r = kept;
}

}  // namespace

void commonResiduals(std::vector<Residual>& before, std::vector<Residual>& after) {
  const std::set<std::string> a = namesOf(before), b = namesOf(after);
  keepOnly(before, b);
  keepOnly(after, a);
}

}  // namespace graintwin::diagnose
