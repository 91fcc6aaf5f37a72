#include "graintwin/compare/replicate_band.h"

#include <algorithm>
#include <cmath>

#include "graintwin/compare/replicate_spread.h"
#include "graintwin/compare/resample.h"
#include "graintwin/core/error.h"

namespace graintwin::compare {
namespace {

// Mean, sample standard deviation, minimum and maximum of `v` appended to the band.
void addPoint(ReplicateBand& b, double x, const std::vector<double>& v) {
  const ReplicateSpread s = replicateSpread(v, 0, 0);
  b.x.push_back(x);
  b.mean.push_back(s.mean);
  b.spread.push_back(s.spread);
  b.low.push_back(*std::min_element(v.begin(), v.end()));
  b.high.push_back(*std::max_element(v.begin(), v.end()));
}

TimeSeries asSeries(const PileProfile& p) {
  return TimeSeries{"profile", "m", p.x, p.h};
}

// `s` at t, its first or last value outside its span.
double heldAt(const TimeSeries& s, double t) {
  if (t <= s.time.front()) return s.value.front();
  if (t >= s.time.back()) return s.value.back();
  return *interpolateAt(s, t);
}

}  // namespace

std::optional<double> ReplicateBand::spreadAt(double at) const {
  if (x.size() < 2) return x.size() == 1 && at == x[0] ? std::optional(spread[0]) : std::nullopt;
  return interpolateAt(TimeSeries{"spread", "", x, spread}, at);
}

ReplicateBand profileBand(const std::vector<PileProfile>& profiles, PileProfile& mean_profile) {
  if (profiles.empty()) throw Error("profile band of no profiles", GT_CODE_LOCATION);
  std::vector<TimeSeries> centred;
  for (const PileProfile& p : profiles) centred.push_back(asSeries(centredOnAxis(p)));
  ReplicateBand band;
  band.replicates = profiles.size();
  std::vector<double> v(profiles.size());
  for (double x : centred[0].time) {
    bool covered = true;
    for (size_t k = 0; k < centred.size() && covered; ++k) {
      const std::optional<double> h = interpolateAt(centred[k], x);
      covered = h.has_value();
      if (h) v[k] = *h;
    }
    if (covered) addPoint(band, x, v);
  }
  mean_profile = PileProfile{band.x, band.mean};
  const double axis = band.x.size() >= 2 ? silhouetteAxis(mean_profile) : 0.0;
  for (double& x : band.x) x -= axis;
  return band;
}

ReplicateBand curveBand(const std::vector<TimeSeries>& series) {
  if (series.empty()) throw Error("curve band of no signals", GT_CODE_LOCATION);
  for (const TimeSeries& s : series)
    if (s.time.empty()) throw Error("curve band of an empty signal", GT_CODE_LOCATION);
  ReplicateBand band;
  band.replicates = series.size();
  std::vector<double> v(series.size());
  for (double t : series[0].time) {
    for (size_t k = 0; k < series.size(); ++k) v[k] = heldAt(series[k], t);
    addPoint(band, t, v);
  }
  return band;
}

}  // namespace graintwin::compare
