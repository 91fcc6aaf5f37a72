#include "graintwin/calibrate/sensitivity_study.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "campaign_runs.h"
#include "graintwin/core/student_t.h"
#include "graintwin/core/error.h"

namespace graintwin::calibrate {

namespace {

namespace fs = std::filesystem;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The design: for each seed, the centre, then each parameter's low and high end.
std::vector<Eigen::VectorXd> designPoints(size_t d) {
  std::vector<Eigen::VectorXd> points{Eigen::VectorXd::Constant(static_cast<Eigen::Index>(d), 0.5)};
  for (size_t p = 0; p < d; ++p)
    for (double end : {0.0, 1.0}) {
      points.push_back(points.front());
      points.back()[static_cast<Eigen::Index>(p)] = end;
    }
  return points;
}

// Which design point a run is: -1 the centre, 2 p the low end of p, 2 p + 1 its high end.
int pointOf(const CampaignRun& r) {
  for (size_t p = 0; p < r.unit.size(); ++p) {
    if (r.unit[p] == 0.0) return 2 * static_cast<int>(p);
    if (r.unit[p] == 1.0) return 2 * static_cast<int>(p) + 1;
  }
  return -1;
}

struct Sample {
  double sum = 0, sum2 = 0;
  int n = 0;
  void add(double v) {
    sum += v;
    sum2 += v * v;
    ++n;
  }
  double mean() const { return n ? sum / n : kNaN; }
  double squares() const { return n ? std::max(0.0, sum2 - sum * sum / n) : 0; }
};

// The observables (recording-prefixed metric keys) every done run has, with their units.
std::map<std::string, std::string> commonObservables(const CampaignSpec& spec,
                                                     const std::vector<CampaignRun>& runs) {
  const std::vector<std::string> names = recordingNames(spec.recordings);
  std::map<std::string, std::string> keys;
  bool first = true;
  for (const auto& r : runs) {
    if (r.status != RunStatus::done) continue;
    std::map<std::string, std::string> here;
    for (size_t k = 0; k < r.results.size(); ++k)
      for (const auto& [key, v] : r.results[k].values) here[names[k] + "." + key] = v.unit;
    if (first) {
      keys = here;
      first = false;
      continue;
    }
    for (auto it = keys.begin(); it != keys.end();)
      it = here.count(it->first) ? std::next(it) : keys.erase(it);
  }
  return keys;
}

double valueOf(const CampaignRun& r, const std::vector<std::string>& names,
               const std::string& key) {
  for (size_t k = 0; k < names.size(); ++k) {
    const std::string prefix = names[k] + ".";
    if (key.rfind(prefix, 0) != 0) continue;
    const auto it = r.results[k].values.find(key.substr(prefix.size()));
    if (it != r.results[k].values.end()) return it->second.simulation;
  }
  return kNaN;
}

}  // namespace

std::string observableQuantity(const std::string& observable) {
  static const std::map<std::string, std::string> names = {
      {"angle_left_difference_deg", "left flank angle"},
      {"angle_right_difference_deg", "right flank angle"},
      {"pile_height_error_rel", "pile height"},
      {"bulk_density_error_rel", "bulk density"},
      {"column_failed_mismatch", "column failed (1) or stood (0)"},
      {"mass_flow_rate_error_rel", "mass flow rate"},
      {"discharge_time_error_rel", "discharge time"},
      {"discharged_mass_error_rel", "discharged mass"},
      {"arrival_time_offset_s", "arrival time"},
      {"drained_angle_difference_deg", "drained angle"}};
  const auto dot = observable.rfind('.');
  const std::string recording = dot == std::string::npos ? "" : observable.substr(0, dot);
  const std::string key = observable.substr(dot == std::string::npos ? 0 : dot + 1);
  const auto it = names.find(key);
  const std::string what = it != names.end() ? it->second : key;
  return recording.empty() ? what : recording + ": " + what;
}

void analyseSensitivity(const CampaignSpec& spec, SensitivityResult& result) {
  result.effects.clear();
  const size_t d = spec.parameters.size();
  const std::vector<std::string> names = recordingNames(spec.recordings);
  for (const auto& [key, unit] : commonObservables(spec, result.runs)) {
    Sample centre;
    std::vector<Sample> end(2 * d);
    for (const auto& r : result.runs) {
      if (r.status != RunStatus::done) continue;
      const double v = valueOf(r, names, key);
      if (!std::isfinite(v)) continue;
      const int point = pointOf(r);
      (point < 0 ? centre : end[static_cast<size_t>(point)]).add(v);
    }
    double squares = centre.squares(), dof = std::max(0, centre.n - 1);
    for (const Sample& s : end) {
      squares += s.squares();
      dof += std::max(0, s.n - 1);
    }
    const double scatter = dof > 0 ? std::sqrt(squares / dof) : kNaN;
    for (size_t p = 0; p < d; ++p) {
      const Sample& lo = end[2 * p];
      const Sample& hi = end[2 * p + 1];
      if (lo.n == 0 || hi.n == 0) continue;
      SensitivityEffect e;
      e.observable = key;
      e.unit = unit;
      e.parameter = p;
      e.low = spec.parameters[p].lo;
      e.high = spec.parameters[p].hi;
      e.low_mean = lo.mean();
      e.high_mean = hi.mean();
      e.centre_mean = centre.mean();
      e.change = e.high_mean - e.low_mean;
      e.scatter = scatter;
      e.degrees_of_freedom = dof;
      const double half = dof > 0 ? stats::studentTQuantile(0.975, dof) * scatter *
                                        std::sqrt(1.0 / lo.n + 1.0 / hi.n)
                                  : kNaN;
      e.change_lo95 = e.change - half;
      e.change_hi95 = e.change + half;
      e.moves = std::isfinite(half) && (e.change_lo95 > 0 || e.change_hi95 < 0);
      e.relative_change = std::isfinite(e.centre_mean) && e.centre_mean != 0
                              ? e.change / std::abs(e.centre_mean)
                              : kNaN;
      result.effects.push_back(e);
    }
  }
  result.trends = seedTrends(spec, result.effects);
}

SensitivityResult runSensitivity(const CampaignSpec& spec, const std::string& directory,
                                 RunExecutor& executor, const CampaignOptions& o) {
  checkCampaignSpec(spec);
  if (spec.mode != CampaignMode::sensitivity)
    throw Error("runSensitivity: the spec is not a sensitivity study", GT_CODE_LOCATION);
  const ParameterSpace space = detail::spaceOf(spec);
  CampaignStore store = detail::openStore(spec, directory, executor, o);
  auto stopped = [&] { return o.stop && o.stop(); };
  detail::execute(store.pending(), spec, directory, executor, store, o);
  if (!stopped() && store.runs().empty()) {
    const std::vector<Eigen::VectorXd> points = designPoints(spec.parameters.size());
    std::vector<CampaignRun> runs;
    for (int seed = 0; seed < spec.replicates; ++seed)
      for (const Eigen::VectorXd& u : points)
        runs.push_back(
            detail::newRun(spec, space, static_cast<int>(runs.size()), 0, RunPurpose::start, u));
    store.propose(runs);
    if (o.progress)
      o.progress("calibrate: sensitivity study of " + std::to_string(points.size()) + " points x " +
                 std::to_string(spec.replicates) + " seeds = " + std::to_string(runs.size()) +
                 " runs");
    detail::execute(runs, spec, directory, executor, store, o);
  }
  SensitivityResult result;
  result.stopped = stopped();
  if (!result.stopped && !store.closed()) store.close("design done");
  result.runs = store.runs();
  for (const auto& r : result.runs)
    for (const auto& x : r.results) {
      result.wall_time += x.wall_time;
      result.simulations += r.status == RunStatus::pending ? 0 : 1;
    }
  if (!result.stopped) analyseSensitivity(spec, result);
  return result;
}

}  // namespace graintwin::calibrate
