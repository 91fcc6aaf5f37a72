// Private to sim/rigs: a pile profile as the rig reports write it, in summary.json ({x_key, h_mm}
// in mm, rounded to the micrometre) and as a result.h5 group (kind = "profile", x and h in mm).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../output/h5_util.h"
#include "graintwin/core/pile_profile.h"

namespace graintwin::sim::rigs {

inline nlohmann::json profileJson(const PileProfile& p, const char* x_key) {
  constexpr double kToMm = 1e3;
  std::vector<double> x, h;
  for (size_t i = 0; i < p.size(); ++i) {
    x.push_back(std::round(p.x[i] * kToMm * 1e3) / 1e3);
    h.push_back(std::round(p.h[i] * kToMm * 1e3) / 1e3);
  }
  return {{x_key, x}, {"h_mm", h}};
}

// The group `name` under `parent`, whose HDF5 path is `where` (for error messages).
inline void writeProfile(hid_t parent, const std::string& where, const std::string& name,
                         const PileProfile& p) {
  constexpr double kToMm = 1e3;
  h5::Handle g = h5::createGroup(parent, name, where + "/" + name);
  h5::writeAttr(g, "kind", std::string("profile"));
  std::vector<double> x(p.x), h(p.h);
  for (double& v : x) v *= kToMm;
  for (double& v : h) v *= kToMm;
  h5::writeDoubles(g, "x", x, "mm");
  h5::writeDoubles(g, "h", h, "mm");
}

}  // namespace graintwin::sim::rigs
