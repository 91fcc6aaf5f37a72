#include "graintwin/vision/observables_json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "graintwin/core/units.h"

namespace graintwin::vision {
namespace {

nlohmann::json angleOrNull(const FlankFit& f) {
  return f.valid ? nlohmann::json(f.angle / units::deg) : nlohmann::json(nullptr);
}

nlohmann::json profileJson(const PileProfile& p) {
  nlohmann::json x = nlohmann::json::array(), h = nlohmann::json::array();
  for (size_t i = 0; i < p.size(); ++i) {
    x.push_back(p.x[i] / units::mm);
    h.push_back(p.h[i] / units::mm);
  }
  return {{"x_mm", x}, {"h_mm", h}};
}

// x_min / x_max from the pile axis, as the profile's x (the fit itself is in the frame before
// centring, where the axis lies at `axis_x`).
nlohmann::json flankDetail(const FlankFit& f, double axis_x) {
  auto x = [&](double v) {
    return f.valid ? nlohmann::json((v - axis_x) / units::mm) : nlohmann::json(nullptr);
  };
  return {{"valid", f.valid},
          {"points", f.points},
          {"angle_deg", angleOrNull(f)},
          {"angle_stderr_deg", f.angle_stderr / units::deg},
          {"x_min_mm", x(f.x_min)},
          {"x_max_mm", x(f.x_max)}};
}

// A number with its last bits of rounding noise removed: 10 significant digits, which the JSON
// writer then prints in its shortest form (3, not 3.0000000000000804).
double tidy(double v) {
  if (!std::isfinite(v) || v == 0) return v;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return std::strtod(buf, nullptr);
}

}  // namespace

nlohmann::json pileObservablesJson(const PileObservables& o, const PileProfile& centred) {
  const bool both = o.left.valid && o.right.valid;
  nlohmann::json j;
  j["pile_height_mm"] = o.pile_height / units::mm;
  j["base_diameter_mm"] = o.base_diameter / units::mm;
  j["angle_left_deg"] = angleOrNull(o.left);
  j["angle_right_deg"] = angleOrNull(o.right);
  j["angle_of_repose_deg"] =
      both ? nlohmann::json(o.angle_of_repose / units::deg) : nlohmann::json(nullptr);
  j["angle_fit_stderr_deg"] =
      both ? nlohmann::json(o.angle_fit_stderr / units::deg) : nlohmann::json(nullptr);
  j["profile"] = profileJson(centred);
  j["flank_fits"] = {{"left", flankDetail(o.left, o.axis_x)},
                     {"right", flankDetail(o.right, o.axis_x)}};
  j["warnings"] = o.warnings;
  return j;
}

nlohmann::json drumObservablesJson(const DrumResult& d) {
  nlohmann::json x = nlohmann::json::array(), h = nlohmann::json::array();
  for (size_t i = 0; i < d.surface_x.size(); ++i) {
    x.push_back(d.surface_x[i] / units::mm);
    h.push_back(d.surface_h[i] / units::mm);
  }
  return {{"dynamic_angle_deg", d.dynamic_angle / units::deg},
          {"dynamic_angle_stderr_deg", d.dynamic_angle_stderr / units::deg},
          {"surface_rises_to", d.rises_to_right ? "right" : "left"},
          {"angle_upper_third_deg", d.angle_upper / units::deg},
          {"angle_lower_third_deg", d.angle_lower / units::deg},
          {"occupied_fraction", d.occupied_fraction},
          {"free_surface", {{"x_mm", x}, {"h_mm", h}}},
          {"fit",
           {{"x_min_mm", d.fit_x_min / units::mm},
            {"x_max_mm", d.fit_x_max / units::mm},
            {"points", d.fit.points},
            {"rms_residual_mm", d.fit.rms_residual / units::mm}}},
          {"drum",
           {{"centre_px", {d.circle.centre.x, d.circle.centre.y}}, {"radius_px", d.circle.radius}}},
          {"warnings", d.warnings}};
}

nlohmann::json hopperObservablesJson(const HopperImageResult& r) {
  const DrainedAngle& d = r.drained;
  const bool both = d.left.valid && d.right.valid;
  return {
      {"drained_angle_deg", both ? nlohmann::json(d.angle / units::deg) : nlohmann::json(nullptr)},
      {"drained_angle_stderr_deg",
       both ? nlohmann::json(d.angle_stderr / units::deg) : nlohmann::json(nullptr)},
      {"drained_angle_left_deg", angleOrNull(d.left)},
      {"drained_angle_right_deg", angleOrNull(d.right)},
      {"crater_depth_mm", d.crater_depth / units::mm},
      {"mean_surface_height_mm", r.mean_height / units::mm},
      {"free_surface", profileJson(r.surface)},
      {"warnings", d.warnings}};
}

nlohmann::json baseJson(const BaseEstimate& b, double axis_u) {
  const double tilt = std::atan2(b.right_px.y - b.left_px.y, b.right_px.x - b.left_px.x);
  nlohmann::json j = {{"row_px", b.rowAt(axis_u)},
                      {"method", baseMethodName(b.method)},
                      {"confidence", b.confidence},
                      {"left_px", {b.left_px.x, b.left_px.y}},
                      {"right_px", {b.right_px.x, b.right_px.y}},
                      {"tilt_deg", tilt / units::deg}};
  if (!b.doubt.empty()) j["doubt"] = b.doubt;
  return j;
}

void tidyNumbers(nlohmann::json& j) {
  if (j.is_number_float())
    j = tidy(j.get<double>());
  else if (j.is_structured())
    for (auto& v : j) tidyNumbers(v);
}

std::string profileCsv(const PileProfile& p) {
  std::ostringstream s;
  s << "x_mm,h_mm\n";
  char buf[64];
  for (size_t i = 0; i < p.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.4f,%.4f\n", p.x[i] / units::mm, p.h[i] / units::mm);
    s << buf;
  }
  return s.str();
}

}  // namespace graintwin::vision
