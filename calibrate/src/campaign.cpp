#include "graintwin/calibrate/campaign.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "campaign_runs.h"
#include "graintwin/calibrate/calibrator.h"
#include "graintwin/calibrate/parameter_space.h"
#include "graintwin/calibrate/scatter.h"
#include "graintwin/calibrate/sobol.h"
#include "graintwin/calibrate/twin_observables.h"
#include "graintwin/core/error.h"
#include "graintwin/core/number_text.h"

namespace graintwin::calibrate {

namespace {

namespace fs = std::filesystem;
using detail::execute;
using detail::newRun;
using detail::spaceOf;

constexpr double kGainFraction = 0.1;  // stop when EI < 0.1 x the misfit's scatter

const double kNaN = std::numeric_limits<double>::quiet_NaN();

void say(const CampaignOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

std::vector<const CampaignRun*> doneRuns(const std::vector<CampaignRun>& runs) {
  std::vector<const CampaignRun*> d;
  for (const auto& r : runs)
    if (r.status == RunStatus::done) d.push_back(&r);
  return d;
}

bool hasPurpose(const CampaignStore& s, RunPurpose p) {
  return std::any_of(s.runs().begin(), s.runs().end(),
                     [&](const CampaignRun& r) { return r.purpose == p; });
}

// Groups of done runs at the same unit point (two or more): the replicates and any repeats.
std::vector<std::vector<const CampaignRun*>> replicateGroups(
    const std::vector<const CampaignRun*>& done) {
  std::map<std::vector<double>, std::vector<const CampaignRun*>> by_point;
  for (const auto* r : done) by_point[r->unit].push_back(r);
  std::vector<std::vector<const CampaignRun*>> groups;
  for (auto& [unit, runs] : by_point)
    if (runs.size() >= 2) groups.push_back(runs);
  return groups;
}

// The targets: one per recording and observable present in every done run, with the
// measurement uncertainty and the run-to-run scatter pooled over the replicate groups.
std::vector<Target> targetsOf(const CampaignSpec& spec, const std::vector<CampaignRun>& runs) {
  const auto done = doneRuns(runs);
  std::vector<Target> targets;
  std::vector<const CampaignRun*> start;
  for (const auto* r : done)
    if (r->purpose == RunPurpose::start) start.push_back(r);
  if (start.empty()) return targets;
  const std::vector<std::string> names = recordingNames(spec.recordings);
  const auto groups = replicateGroups(done);
  // The observables every finished start run has: fixed once the start design is done, so that
  // a later run without one (a column that did not collapse, a hopper that jammed) is left out
  // of the surrogates instead of changing the objective for every run.
  for (size_t k = 0; k < spec.recordings.size(); ++k)
    for (const auto& [key, v] : start.front()->results[k].values) {
      bool everywhere = true;
      for (const auto* r : start) everywhere = everywhere && r->results[k].values.count(key);
      if (!everywhere) continue;
      std::vector<std::vector<double>> values;
      for (const auto& g : groups) {
        values.emplace_back();
        for (const auto* r : g)
          if (r->results[k].values.count(key))
            values.back().push_back(r->results[k].values.at(key).simulation);
      }
      const ScatterEstimate scatter = pooledScatter(values);
      Target t(names[k] + "." + key, v.experiment, v.uncertainty, scatter.sd);
      t.scatterDegreesOfFreedom = scatter.degreesOfFreedom;
      if (t.measurementSd > 0 || t.scatterSd > 0) targets.push_back(t);
    }
  return targets;
}

Eigen::VectorXd observablesOf(const CampaignRun& r, const std::vector<Target>& targets,
                              const CampaignSpec& spec) {
  const std::vector<std::string> names = recordingNames(spec.recordings);
  Eigen::VectorXd y(static_cast<Eigen::Index>(targets.size()));
  for (size_t i = 0; i < targets.size(); ++i) {
    y[static_cast<Eigen::Index>(i)] = kNaN;
    for (size_t k = 0; k < names.size(); ++k) {
      const std::string prefix = names[k] + ".";
      if (targets[i].name.rfind(prefix, 0) != 0) continue;
      const auto it = r.results[k].values.find(targets[i].name.substr(prefix.size()));
      if (it != r.results[k].values.end()) y[static_cast<Eigen::Index>(i)] = it->second.simulation;
    }
  }
  return y;
}

int simulationsUsed(const CampaignStore& s, const CampaignSpec& spec) {
  return static_cast<int>(s.runs().size()) * simulationsPerRun(spec);
}

// The best done run by misfit (NaN misfits skipped); -1 when none.
int bestRun(const std::vector<CampaignRun>& runs, const std::vector<double>& misfit) {
  int best = -1;
  for (size_t i = 0; i < runs.size(); ++i)
    if (std::isfinite(misfit[i]) && (best < 0 || misfit[i] < misfit[static_cast<size_t>(best)]))
      best = static_cast<int>(i);
  return best;
}

// After the start design: at least two start runs finished and they give an observable with an
// uncertainty; otherwise the campaign cannot go on, and says why (exit 2: the recordings or
// ranges are what to change), naming a failed run's log.
void requireUsableStart(const CampaignStore& store, const CampaignSpec& spec,
                        const std::string& directory) {
  int finished = 0;
  std::string failure;
  for (const auto& r : store.runs())
    if (r.purpose == RunPurpose::start) {
      finished += r.status == RunStatus::done ? 1 : 0;
      if (r.status == RunStatus::failed && failure.empty()) failure = r.message;
    }
  if (finished < 2)
    GT_INPUT_ERROR((InputLocation{directory + "/runs", 0, 0, "RECORDING"}),
                   std::to_string(finished) +
                       " of the start design's runs finished, 2 are "
                       "needed; the twin failed: " +
                       failure);
  if (targetsOf(spec, store.runs()).empty())
    GT_INPUT_ERROR((InputLocation{directory + "/runs", 0, 0, "RECORDING"}),
                   "the twins of the recordings give no two-sided metric with an uncertainty "
                   "(flank angles, pile height, bulk density, discharge time, flow rate): "
                   "nothing to calibrate against");
}

// The ask/tell object told every done run in id order (the store's order: the same on a
// resume and under any executor), with the start design's size.
Calibrator calibratorOf(const CampaignSpec& spec, const ParameterSpace& space,
                        const std::vector<CampaignRun>& runs, const std::vector<Target>& targets) {
  CalibratorOptions options;
  options.designSize = startRunsFor(spec);
  Calibrator c(space, targets, spec.seed, options);
  for (const auto* r : doneRuns(runs)) {
    const Eigen::VectorXd y = observablesOf(*r, targets, spec);
    if (!y.allFinite()) continue;
    c.tell({Eigen::Map<const Eigen::VectorXd>(r->values.data(),
                                              static_cast<Eigen::Index>(r->values.size())),
            y});
  }
  return c;
}

// Step 3's next batch, or empty when the stopping rule holds (`reason` says which).
std::vector<CampaignRun> nextProposals(const CampaignSpec& spec, const ParameterSpace& space,
                                       const CampaignStore& store,
                                       const std::vector<Target>& targets, std::string& reason) {
  const int left_runs = (spec.budget - simulationsUsed(store, spec)) / simulationsPerRun(spec);
  if (left_runs <= 0) {
    reason = "budget";
    return {};
  }
  const Calibrator c = calibratorOf(spec, space, store.runs(), targets);
  // The rule needs proposals behind it: replicates (runs after the design too, for the
  // Calibrator) explore nothing.
  const auto proposals =
      std::count_if(store.runs().begin(), store.runs().end(), [](const CampaignRun& r) {
        return r.purpose == RunPurpose::proposal && r.status == RunStatus::done;
      });
  if (proposals >= std::max(2, space.dimension()) && c.converged(kGainFraction)) {
    reason = "expected gain below the scatter";
    return {};
  }
  const int batch = store.nextBatch();
  std::vector<CampaignRun> out;
  int id = static_cast<int>(store.runs().size());
  for (const Eigen::VectorXd& values : c.ask(std::min(store.batchSize(), left_runs)))
    out.push_back(newRun(spec, space, id++, batch, RunPurpose::proposal, space.toUnit(values)));
  return out;
}

void finishWithPosterior(const CampaignSpec& spec, const ParameterSpace& space,
                         CampaignResult& result) {
  const Calibrator c = calibratorOf(spec, space, result.runs, result.targets);
  result.posterior = c.posterior();
  const auto surrogates = c.observableSurrogates();
  std::vector<const Surrogate*> pointers;
  for (const auto& g : surrogates) pointers.push_back(g.get());
  result.sensitivities = sensitivitiesAt(pointers, result.targets, result.posterior.medianUnit);
  result.verdicts = c.verdicts(result.posterior);
}

}  // namespace

std::uint64_t runSeed(std::uint64_t seed, int id) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(id + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return 1 + z % 2147483646ull;
}

std::vector<std::string> recordingNames(const std::vector<std::string>& recordings) {
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const auto& r : recordings) {
    fs::path p(r);
    if (p.filename().empty()) p = p.parent_path();
    std::string base = p.stem().string(), name = base;
    for (int k = 2; used.count(name); ++k) name = base + "-" + std::to_string(k);
    used.insert(name);
    names.push_back(name);
  }
  return names;
}

std::vector<double> runMisfits(const CampaignSpec& spec, const std::vector<CampaignRun>& runs,
                               const std::vector<Target>& targets) {
  std::vector<double> m(runs.size(), kNaN);
  if (targets.empty()) return m;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].status != RunStatus::done) continue;
    const Eigen::VectorXd y = observablesOf(runs[i], targets, spec);
    if (y.allFinite()) m[i] = misfit(targets, y);
  }
  return m;
}

CampaignResult runCampaign(const CampaignSpec& spec, const std::string& directory,
                           RunExecutor& executor, const CampaignOptions& o) {
  checkCampaignSpec(spec);
  const ParameterSpace space = spaceOf(spec);
  CampaignStore store = detail::openStore(spec, directory, executor, o);
  auto stopped = [&] { return o.stop && o.stop(); };
  std::string reason;
  // Pending runs of a killed campaign first, with their parameters and seeds.
  execute(store.pending(), spec, directory, executor, store, o);
  if (!stopped() && !hasPurpose(store, RunPurpose::start)) {
    const SobolSequence sobol(space.dimension(), spec.seed);
    const Eigen::MatrixXd pts = sobol.points(0, startRunsFor(spec));
    std::vector<CampaignRun> runs;
    for (Eigen::Index i = 0; i < pts.rows(); ++i)
      runs.push_back(
          newRun(spec, space, static_cast<int>(i), 0, RunPurpose::start, pts.row(i).transpose()));
    store.propose(runs);
    say(o, "calibrate: start design of " + std::to_string(runs.size()) + " runs");
    execute(runs, spec, directory, executor, store, o);
  }
  if (!stopped()) requireUsableStart(store, spec, directory);
  if (!stopped() && spec.replicates > 0 && !hasPurpose(store, RunPurpose::replicate)) {
    const std::vector<Target> measured = targetsOf(spec, store.runs());
    const int best = bestRun(store.runs(), runMisfits(spec, store.runs(), measured));
    GT_ASSERT(best >= 0);  // requireUsableStart
    std::vector<CampaignRun> runs;
    const auto& b = store.runs()[static_cast<size_t>(best)];
    const Eigen::VectorXd u =
        Eigen::Map<const Eigen::VectorXd>(b.unit.data(), static_cast<Eigen::Index>(b.unit.size()));
    for (int k = 0; k < spec.replicates; ++k)
      runs.push_back(newRun(spec, space, static_cast<int>(store.runs().size()) + k,
                            store.nextBatch(), RunPurpose::replicate, u));
    store.propose(runs);
    say(o, "calibrate: " + std::to_string(runs.size()) + " replicates of run " +
               std::to_string(best) + " for the run-to-run scatter");
    execute(runs, spec, directory, executor, store, o);
  }
  while (!stopped() && reason.empty()) {
    if (store.closed()) {
      reason = store.endReason();
      break;
    }
    const std::vector<Target> targets = targetsOf(spec, store.runs());
    const std::vector<CampaignRun> runs = nextProposals(spec, space, store, targets, reason);
    if (runs.empty()) break;
    store.propose(runs);
    execute(runs, spec, directory, executor, store, o);
  }
  CampaignResult result;
  result.stopped = stopped();
  if (!result.stopped && !store.closed()) store.close(reason);
  result.end_reason = result.stopped ? "stopped" : store.endReason();
  result.runs = store.runs();
  result.targets = targetsOf(spec, result.runs);
  result.misfit = runMisfits(spec, result.runs, result.targets);
  result.best_run = bestRun(result.runs, result.misfit);
  for (const auto& r : result.runs)
    for (const auto& x : r.results) {
      result.wall_time += x.wall_time;
      result.simulations += r.status == RunStatus::pending ? 0 : 1;
    }
  if (!result.stopped) finishWithPosterior(spec, space, result);
  return result;
}

}  // namespace graintwin::calibrate
