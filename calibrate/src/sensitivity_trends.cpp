// The seed's seven trends (shared/reference/rigs.md, "What the seed found") checked against a
// sensitivity study's measured effects, where its parameters and observables test them.
#include <cmath>
#include <optional>
#include <sstream>

#include "graintwin/calibrate/sensitivity_study.h"
#include "graintwin/core/number_text.h"
#include "graintwin/sim/rigs/rig_file.h"

namespace graintwin::calibrate {

namespace {

// Thresholds of "hardly changes" (trend 3): a tenth of a typical 2 deg flank tolerance's
// resolution is too strict for a chaotic pile; the seed's own reading was by eye, so: below
// 1 deg and below 3 % of the height, or not distinguishable from 0 at all.
constexpr double kHardlyDeg = 1.0;
constexpr double kHardlyRelative = 0.03;

std::optional<size_t> parameterNamed(const CampaignSpec& spec, const std::string& dotted_suffix) {
  for (size_t p = 0; p < spec.parameters.size(); ++p) {
    const std::string key = sim::rigs::expandKeyAlias(spec.parameters[p].key);
    if (key.size() >= dotted_suffix.size() &&
        key.compare(key.size() - dotted_suffix.size(), dotted_suffix.size(), dotted_suffix) == 0)
      return p;
  }
  return std::nullopt;
}

// The effect of parameter p on the first observable whose metric key is `metric`.
const SensitivityEffect* effectOn(const std::vector<SensitivityEffect>& effects, size_t p,
                                  const std::string& metric) {
  for (const auto& e : effects) {
    const auto dot = e.observable.rfind('.');
    if (e.parameter == p && e.observable.substr(dot + 1) == metric) return &e;
  }
  return nullptr;
}

std::string percent(double relative) {
  return numberText(100 * relative, 3) + " %";
}

// "moves the pile height by -12.3 % (-4.1 mm, 95 % interval -5.0 to -3.2 mm)".
std::string describe(const SensitivityEffect& e, const CampaignSpec& spec) {
  std::ostringstream s;
  s << spec.parameters[e.parameter].key << " from " << numberText(e.low, 3) << " to "
    << numberText(e.high, 3) << " moves the " << observableQuantity(e.observable) << " by "
    << numberText(e.change, 3) << " " << e.unit;
  if (std::isfinite(e.relative_change)) s << " (" << percent(e.relative_change) << ")";
  s << ", 95 % interval " << numberText(e.change_lo95, 3) << " to " << numberText(e.change_hi95, 3)
    << (e.moves ? "" : ": not distinguishable from 0");
  return s.str();
}

TrendCheck notTested(int n, const std::string& claim, const std::string& needs) {
  return {n, claim, "not tested", needs};
}

const char* kAngle = "angle_left_difference_deg";
const char* kAngleRight = "angle_right_difference_deg";
const char* kHeight = "pile_height_error_rel";
const char* kDensity = "bulk_density_error_rel";
const char* kFlow = "mass_flow_rate_error_rel";

TrendCheck trendOne(const CampaignSpec& spec, const std::vector<SensitivityEffect>& e) {
  const std::string claim =
      "Raising mu_r changes pile height much more than raising mu_s; mu_s governs more the angle.";
  const auto mu_s = parameterNamed(spec, "particle_particle.static_friction");
  const auto mu_r = parameterNamed(spec, "particle_particle.rolling_friction");
  if (!mu_s || !mu_r)
    return notTested(1, claim, "needs both mu_s and mu_r as --param of a slump recording");
  const SensitivityEffect* hs = effectOn(e, *mu_s, kHeight);
  const SensitivityEffect* hr = effectOn(e, *mu_r, kHeight);
  if (!hs || !hr || !std::isfinite(hs->relative_change) || !std::isfinite(hr->relative_change))
    return notTested(1, claim, "needs a pile height in the recordings (a slump)");
  const bool more = hr->moves && std::abs(hr->relative_change) > std::abs(hs->relative_change);
  std::string evidence = describe(*hr, spec) + "; " + describe(*hs, spec);
  const SensitivityEffect* as = effectOn(e, *mu_s, kAngle);
  const SensitivityEffect* ar = effectOn(e, *mu_r, kAngle);
  if (as && ar) evidence += "; " + describe(*as, spec) + "; " + describe(*ar, spec);
  evidence += " (over the ranges given: the claim compares the ranges the seed tried)";
  return {1, claim, more ? "reproduced" : "not reproduced", evidence};
}

TrendCheck trendTwo(const CampaignSpec& spec, const std::vector<SensitivityEffect>& e) {
  const std::string claim = "mu_r = 1 % of mu_s is far too little, even with high mu_s.";
  const auto mu_s = parameterNamed(spec, "particle_particle.static_friction");
  const auto mu_r = parameterNamed(spec, "particle_particle.rolling_friction");
  if (!mu_s || !mu_r)
    return notTested(2, claim,
                     "needs mu_s and mu_r as --param, mu_r's range from about 1 % of mu_s");
  const double mu_s_centre = 0.5 * (spec.parameters[*mu_s].lo + spec.parameters[*mu_s].hi);
  if (spec.parameters[*mu_r].lo > 0.02 * mu_s_centre)
    return notTested(2, claim,
                     "mu_r's range starts at " + numberText(spec.parameters[*mu_r].lo, 3) +
                         ", above 2 % of mu_s (" + numberText(mu_s_centre, 3) +
                         "): start it near 1 % of mu_s");
  const SensitivityEffect* h = effectOn(e, *mu_r, kHeight);
  if (!h || !std::isfinite(h->centre_mean) || h->centre_mean == 0)
    return notTested(2, claim, "needs a pile height in the recordings (a slump)");
  // The low end against the centre: a pile that spreads out loses much of its height.
  const double drop = (h->low_mean - h->centre_mean) / std::abs(h->centre_mean);
  const bool far = drop < -0.1 && h->moves;
  return {2, claim, far ? "reproduced" : "not reproduced",
          "at mu_r = " + numberText(spec.parameters[*mu_r].lo, 3) + " (" +
              percent(spec.parameters[*mu_r].lo / mu_s_centre) + " of mu_s) the pile height is " +
              percent(drop) + " against the centre; " + describe(*h, spec)};
}

TrendCheck trendThree(const CampaignSpec& spec, const std::vector<SensitivityEffect>& e) {
  const std::string claim = "CoR hardly changes angle or height at these low collision speeds.";
  const auto cor = parameterNamed(spec, "particle_particle.restitution");
  if (!cor) return notTested(3, claim, "needs the restitution (cor) as --param of a slump");
  const SensitivityEffect* h = effectOn(e, *cor, kHeight);
  const SensitivityEffect* l = effectOn(e, *cor, kAngle);
  const SensitivityEffect* r = effectOn(e, *cor, kAngleRight);
  if (!h || !l || !r) return notTested(3, claim, "needs a slump recording (angles and height)");
  auto hardly_angle = [](const SensitivityEffect* a) {
    return !a->moves || std::abs(a->change) < kHardlyDeg;
  };
  const bool hardly = hardly_angle(l) && hardly_angle(r) &&
                      (!h->moves || std::abs(h->relative_change) < kHardlyRelative);
  return {3, claim, hardly ? "reproduced" : "not reproduced",
          describe(*l, spec) + "; " + describe(*r, spec) + "; " + describe(*h, spec) +
              " (hardly: not distinguishable from 0, or below 1 deg and 3 %)"};
}

TrendCheck trendFour(const CampaignSpec& spec, const std::vector<SensitivityEffect>& e) {
  const std::string claim =
      "The 60 mm / 150 mm and 100 mm / 100 mm columns give different angles and heights.";
  if (spec.recordings.size() < 2 || spec.parameters.empty())
    return notTested(4, claim, "needs recordings of two column geometries in one study");
  // The centre point of each recording's height, against the pooled scatters.
  std::vector<const SensitivityEffect*> heights;
  for (const auto& x : e)
    if (x.parameter == 0 && x.observable.substr(x.observable.rfind('.') + 1) == kHeight)
      heights.push_back(&x);
  if (heights.size() < 2) return notTested(4, claim, "needs a pile height in two recordings");
  const double diff = heights[1]->centre_mean - heights[0]->centre_mean;
  const double noise = std::hypot(heights[0]->scatter, heights[1]->scatter);
  const bool differ = std::abs(diff) > 3 * noise / std::sqrt(double(spec.replicates));
  return {4, claim, differ ? "reproduced" : "not reproduced",
          "at the centre of the ranges, " + observableQuantity(heights[0]->observable) + " = " +
              numberText(heights[0]->centre_mean, 4) + " " + heights[0]->unit + ", " +
              observableQuantity(heights[1]->observable) + " = " +
              numberText(heights[1]->centre_mean, 4) + " " + heights[1]->unit +
              " (a test of the claim only when the two recordings are of the "
              "two column geometries)"};
}

TrendCheck trendFive(const CampaignSpec& spec, const std::vector<SensitivityEffect>& e) {
  const std::string claim =
      "Bulk density in the tube helps choose between parameter sets that fit the profile equally.";
  std::string moved;
  bool any_density = false;
  for (const auto& x : e) {
    if (x.observable.substr(x.observable.rfind('.') + 1) != kDensity) continue;
    any_density = true;
    if (x.moves) moved += (moved.empty() ? "" : "; ") + describe(x, spec);
  }
  if (!any_density) return notTested(5, claim, "needs the bulk density in a slump recording");
  return {5, claim, moved.empty() ? "not reproduced" : "reproduced",
          moved.empty() ? "no parameter of the study moves the bulk density beyond its scatter"
                        : "the bulk density responds: " + moved};
}

TrendCheck trendSeven(const CampaignSpec& spec, const std::vector<SensitivityEffect>& e) {
  const std::string claim =
      "Scaling particles up 4x works for unconfined flow but tends to restrict hopper flow.";
  const auto scale = parameterNamed(spec, "particles.size_scale");
  if (!scale)
    return notTested(7, claim,
                     "needs particles.size_scale as --param (1 to 4) of a hopper recording");
  const SensitivityEffect* f = effectOn(e, *scale, kFlow);
  if (!f) return notTested(7, claim, "needs a hopper recording (mass flow rate)");
  const bool restricted = f->moves && f->change < 0;
  return {7, claim, restricted ? "reproduced" : "not reproduced", describe(*f, spec)};
}

}  // namespace

std::vector<TrendCheck> seedTrends(const CampaignSpec& spec,
                                   const std::vector<SensitivityEffect>& effects) {
  return {trendOne(spec, effects),
          trendTwo(spec, effects),
          trendThree(spec, effects),
          trendFour(spec, effects),
          trendFive(spec, effects),
          notTested(6,
                    "Cohesion calibrated in one rig does not transfer exactly to another "
                    "(3e6 vs 1.75e6 J/m^3).",
                    "needs a cohesion calibration on each of two rigs (graintwin calibrate on "
                    "each recording, then compare the intervals), not a sensitivity study"),
          trendSeven(spec, effects)};
}

}  // namespace graintwin::calibrate
