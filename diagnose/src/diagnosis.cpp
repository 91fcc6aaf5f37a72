#include "graintwin/diagnose/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "graintwin/calibrate/campaign_outputs.h"
#include "graintwin/core/atomic_file.h"
#include "graintwin/core/config.h"
#include "graintwin/core/error.h"
#include "graintwin/diagnose/judgement.h"
#include "number_words.h"
#include "twin_set.h"

namespace graintwin::diagnose {

namespace {

namespace fs = std::filesystem;
using calibrate::CampaignResult;
using calibrate::CampaignSpec;

constexpr std::uint64_t kTwinSeedSalt = 0x7d1a6;  // the twins' seeds differ from every run's

void say(const DiagnosisOptions& o, const std::string& line) {
  if (o.progress) o.progress(line);
}

bool stopRequested(const DiagnosisOptions& o) {
  return o.stop && o.stop();
}

// One calibrate campaign in DIAG_DIR/<folder>/ (resumed when its store is there), with its
// campaign.toml beside it and its calibrated material.toml written at the end.
CampaignResult runCampaignIn(const CampaignSpec& spec, const std::string& folder,
                             calibrate::RunExecutor& executor, const DiagnosisOptions& o) {
  fs::create_directories(folder);
  writeFileAtomically((fs::path(folder) / "campaign.toml").string(),
                      calibrate::campaignFileText(spec));
  calibrate::CampaignOptions c;
  c.resume = fs::exists(fs::path(folder) / "campaign.json");
  c.progress = [&](const std::string& line) { say(o, "  " + line); };
  c.stop = o.stop;
  c.threads_per_run = o.threads_per_run;
  CampaignResult r = calibrate::runCampaign(spec, folder, executor, c);
  if (!r.stopped)
    writeFileAtomically((fs::path(folder) / "material.toml").string(),
                        calibrate::calibratedMaterialToml(spec, r));
  return r;
}

// The smallest power of two >= 2 d, at least 4: a candidate's start design (its model
// parameters were explored by the baseline already).
int candidateStartRuns(int dimension) {
  int n = 4;
  while (n < 2 * dimension) n *= 2;
  return n;
}

int neededSimulations(const CampaignSpec& s) {
  return (calibrate::startRunsFor(s) + s.replicates) * calibrate::simulationsPerRun(s);
}

// MODEL (the round's start material) with the effect's keys set and tables appended.
std::string candidateMaterialText(const std::string& start, const EffectChange& change,
                                  const std::string& effect_name) {
  const std::string body = ConfigTable::fromFile(start, change.switches).toToml();
  return "# graintwin diagnose: " + start + " with " + effect_name + " added (docs/diagnose.md)\n" +
         body + change.appended_toml;
}

struct ModelState {
  CampaignSpec spec;  // the campaign that calibrated it
  CampaignResult result;
  std::string material;  // its calibrated material.toml (absolute)
  std::string folder;    // relative to DIAG_DIR
  TwinSet twins;
};

struct Context {
  const DiagnosisSpec& spec;
  const std::string& dir;
  calibrate::RunExecutor& executor;
  const DiagnosisOptions& o;
  DiagnosisResult& out;
  std::vector<calibrate::Target> targets;  // the baseline's: the gap's sigmas throughout
  int used = 0;                            // campaign simulations so far

  TwinSet twins(const ModelState& m, std::uint64_t tag) {
    TwinRequest q{&m.spec, &m.result, m.material, m.folder,
                  calibrate::runSeed(spec.model.seed + kTwinSeedSalt, static_cast<int>(tag))};
    return runTwinSet(q, dir, targets, executor, o, out.twin_simulations, out.wall_time);
  }
};

void account(Context& c, const CampaignResult& r) {
  c.used += r.simulations;
  c.out.simulations += r.simulations;
  c.out.wall_time += r.wall_time;
}

std::string candidateSpecSource(int round, const Effect& e) {
  return "graintwin diagnose, round " + std::to_string(round) + ": " + e.id;
}

// Calibrates one candidate: its material file, its campaign, its twins and its score.
void calibrateCandidate(Context& c, const ModelState& model, int round, int index,
                        CandidateResult& cr) {
  const Effect& e = *cr.candidate.effect;
  cr.directory = (fs::path("round-" + std::to_string(round)) / e.id).string();
  const fs::path folder = fs::path(c.dir) / cr.directory;
  fs::create_directories(folder);
  const std::string material = (folder / "model.toml").string();
  writeFileAtomically(material, candidateMaterialText(model.material, cr.candidate.change, e.name));
  CampaignSpec s = model.spec;
  s.material = fs::absolute(material).lexically_normal().string();
  for (const auto& p : cr.candidate.change.parameters) s.parameters.push_back(p);
  s.seed = model.spec.seed + 1000 * static_cast<std::uint64_t>(round) +
           static_cast<std::uint64_t>(index) + 1;
  s.start_runs = candidateStartRuns(static_cast<int>(s.parameters.size()));
  s.source = candidateSpecSource(round, e);
  s.budget = std::min(campaignShare(c.spec), c.spec.budget - c.used);
  cr.spec = s;
  cr.added_parameters = static_cast<int>(cr.candidate.change.parameters.size());
  if (s.budget < neededSimulations(s)) {
    cr.skipped = "the budget left (" + std::to_string(s.budget) +
                 " simulations) does not hold its " + std::to_string(neededSimulations(s)) +
                 " start runs and replicates";
    return;
  }
  say(c.o, "diagnose: round " + std::to_string(round) + ": calibrating " + e.name + " (" +
               std::to_string(s.parameters.size()) + " parameters, budget " +
               std::to_string(s.budget) + ")");
  try {
    cr.campaign = runCampaignIn(s, (folder / "campaign").string(), c.executor, c.o);
  } catch (const InputError& err) {
    // The effect's runs did not give a usable start (every twin failed): not this effect.
    cr.skipped = std::string("its campaign could not go on: ") + err.what();
    return;
  }
  account(c, cr.campaign);
  if (cr.campaign.stopped) return;
  cr.calibrated = true;
  ModelState m{s,
               cr.campaign,
               (folder / "campaign" / "material.toml").string(),
               (fs::path(cr.directory) / "campaign").string(),
               {}};
  cr.twin = c.twins(m, static_cast<std::uint64_t>(100 * round + index + 1));
  cr.criterion = cr.twin.gap + 2.0 * cr.added_parameters;
  const size_t first_new = model.spec.parameters.size();
  if (cr.added_parameters > 0) {
    const auto& est = cr.campaign.posterior.parameters[first_new];
    cr.strength_key = s.parameters[first_new].key;
    cr.strength = est.median;
    cr.strength_lo = est.lo95;
    cr.strength_hi = est.hi95;
  }
}

std::string skipText(const Candidate& cand) {
  if (!cand.why_not.empty()) return "does not apply: " + cand.why_not;
  return "its moves do not match the signature (explains " + number(cand.match.explained, 3) +
         " sigma, contradicts " + number(cand.match.contradicted, 3) + " sigma)";
}

std::set<std::string> rigsOf(const DiagnosisResult& r) {
  std::set<std::string> rigs;
  for (const auto& k : r.baseline.targets) {
    const size_t dot = k.name.find('.');
    const auto q = quantityOf(k.name.substr(dot + 1));
    if (q) rigs.insert(quantityRig(*q));
  }
  return rigs;
}

std::string strengthText(const CandidateResult& c) {
  if (c.strength_key.empty()) return "(no strength: the shape is the change)";
  return c.strength_key + " = " + number(c.strength) + " (95 % interval " + number(c.strength_lo) +
         " to " + number(c.strength_hi) + ")";
}

// Picks the round's winner and the candidates it cannot be told from.
void judgeRound(Context& c, Round& round) {
  const size_t n = round.before.residuals.size();
  std::vector<double> criteria;
  for (const auto& cr : round.candidates)
    criteria.push_back(cr.calibrated && cr.twin.residuals.size() == n
                           ? cr.criterion
                           : std::numeric_limits<double>::quiet_NaN());
  const Judgement j = judgeCandidates(criteria, round.before.gap, static_cast<int>(n));
  const double threshold = j.threshold;
  if (j.winner < 0) {
    int best = -1;
    for (size_t k = 0; k < criteria.size(); ++k)
      if (std::isfinite(criteria[k]) &&
          (best < 0 || criteria[k] < criteria[static_cast<size_t>(best)]))
        best = static_cast<int>(k);
    const bool budget_spent = std::any_of(
        round.candidates.begin(), round.candidates.end(),
        [](const CandidateResult& x) { return x.skipped.rfind("the budget left", 0) == 0; });
    round.verdict =
        "no candidate closes the gap: " +
        (best < 0
             ? std::string(budget_spent ? "the budget is spent: none could be calibrated (a "
                                          "larger --budget would let them)"
                                        : "none could be calibrated")
             : "the best, " + round.candidates[static_cast<size_t>(best)].candidate.effect->name +
                   ", scores " + number(criteria[static_cast<size_t>(best)], 3) + " against " +
                   number(round.before.gap, 3) + " without it (a gain of more than " +
                   number(threshold, 3) + " is needed)");
    return;
  }
  round.winner = j.winner;
  round.not_separable = j.not_separable;
  const auto& win = round.candidates[static_cast<size_t>(j.winner)];
  std::ostringstream v;
  if (round.not_separable.empty()) {
    v << "missing effect: " << win.candidate.effect->name << ", " << strengthText(win)
      << "; the gap falls from " << number(round.before.gap, 3) << " to " << number(win.twin.gap, 3)
      << " (criterion " << number(win.criterion, 3) << ")";
  } else {
    v << "not separable by these recordings: " << win.candidate.effect->name << " (criterion "
      << number(win.criterion, 3) << ")";
    std::string separating;
    for (int k : round.not_separable) {
      const auto& other = round.candidates[static_cast<size_t>(k)];
      v << " and " << other.candidate.effect->name << " (criterion " << number(other.criterion, 3)
        << ")";
      separating +=
          (separating.empty() ? "" : "; ") + std::string("between ") + win.candidate.effect->name +
          " and " + other.candidate.effect->name + ": " +
          separatingRecording(*win.candidate.effect, *other.candidate.effect, rigsOf(c.out));
    }
    v << " fit equally well (criterion difference below " << number(threshold, 3)
      << "); the material keeps the best, provisionally. What would separate them: " << separating;
    round.separating = separating;
  }
  round.verdict = v.str();
}

// One round from `model`: the test, and when it fails the candidates. Returns the winner's
// state when an effect was named confidently (the next round starts from it).
std::optional<ModelState> runRound(Context& c, const ModelState& model, Round& round) {
  round.start_material = model.material;
  round.before = model.twins;
  round.adequacy = testAdequacy(round.before.residuals, c.spec.alpha);
  round.signature = residualSignature(round.before.residuals);
  say(c.o, "diagnose: round " + std::to_string(round.index) + ": " + round.adequacy.text);
  if (round.adequacy.adequate) {
    round.verdict = "no missing effect: " + round.adequacy.text;
    return std::nullopt;
  }
  say(c.o, "diagnose: where it disagrees: " + round.signature.text);
  CampaignSpec facts_spec = model.spec;
  facts_spec.material = model.material;
  const ModelFacts facts = modelFacts(facts_spec);
  const std::vector<Candidate> ranked =
      rankCandidates(facts, round.signature, &model.result.sensitivities);
  // The plausible ones in their order, then (when fewer than --candidates are) the next
  // applicable ones by score: the signature orders, the calibration decides.
  const auto plausible =
      static_cast<int>(std::count_if(ranked.begin(), ranked.end(), [](const Candidate& x) {
        return x.why_not.empty() && x.match.plausible();
      }));
  int tried = 0, fillers = std::max(0, c.spec.candidates - plausible);
  for (const Candidate& cand : ranked) {
    CandidateResult cr;
    cr.candidate = cand;
    const bool fill = cand.why_not.empty() && !cand.match.plausible() && fillers > 0;
    if (!cand.why_not.empty() || (!cand.match.plausible() && !fill))
      cr.skipped = skipText(cand);
    else if (tried >= c.spec.candidates)
      cr.skipped = "plausible, beyond the " + std::to_string(c.spec.candidates) +
                   " candidates calibrated per round (--candidates)";
    else if (!stopRequested(c.o)) {
      fillers -= fill ? 1 : 0;
      calibrateCandidate(c, model, round.index, tried++, cr);
    }
    round.candidates.push_back(cr);
    if (stopRequested(c.o)) {
      c.out.stopped = true;
      return std::nullopt;
    }
  }
  judgeRound(c, round);
  say(c.o, "diagnose: round " + std::to_string(round.index) + ": " + round.verdict);
  if (round.winner < 0) return std::nullopt;
  const auto& win = round.candidates[static_cast<size_t>(round.winner)];
  ModelState next{win.spec, win.campaign,
                  (fs::path(c.dir) / win.directory / "campaign" / "material.toml").string(),
                  (fs::path(win.directory) / "campaign").string(), win.twin};
  next.spec.material = win.spec.material;
  return next;
}

void concludeVerdict(DiagnosisResult& r) {
  const Round& first = r.rounds.front();
  const Round& last = r.rounds.back();
  if (first.adequacy.adequate) {
    r.verdict = "no missing effect";
    r.verdict_text = first.verdict + "; nothing added";
    return;
  }
  for (const auto& round : r.rounds)
    if (round.winner >= 0)
      r.named.push_back(round.candidates[static_cast<size_t>(round.winner)].candidate.effect->id);
  if (!last.not_separable.empty())
    r.verdict = "not separable";
  else if (r.named.empty())
    r.verdict = "no candidate closes the gap";
  else
    r.verdict = "missing effect";
  std::ostringstream t;
  for (const auto& round : r.rounds)
    t << (round.index > 1 ? " Then, round " : "Round ") << round.index << ": " << round.verdict
      << ".";
  r.verdict_text = t.str();
}

}  // namespace

DiagnosisResult runDiagnosis(const DiagnosisSpec& spec, const std::string& directory,
                             calibrate::RunExecutor& executor, const DiagnosisOptions& o) {
  checkDiagnosisSpec(spec);
  DiagnosisResult out;
  Context c{spec, directory, executor, o, out, {}, 0};
  ModelState model;
  model.spec = spec.model;
  model.spec.budget = campaignShare(spec);
  model.folder = "baseline";
  out.baseline_spec = model.spec;
  say(o, "diagnose: baseline calibration of " + spec.model.material + " (budget " +
             std::to_string(model.spec.budget) + ")");
  model.result =
      runCampaignIn(model.spec, (fs::path(directory) / "baseline").string(), executor, o);
  out.baseline = model.result;
  account(c, model.result);
  if (model.result.stopped) {
    out.stopped = true;
    return out;
  }
  c.targets = model.result.targets;
  model.material = (fs::path(directory) / "baseline" / "material.toml").string();
  model.twins = c.twins(model, 0);
  out.gap_before = model.twins.gap;
  ModelState final_model = model;
  for (int r = 1; r <= spec.rounds && !stopRequested(o); ++r) {
    Round round;
    round.index = r;
    const std::optional<ModelState> next = runRound(c, model, round);
    out.rounds.push_back(round);
    if (out.stopped) return out;
    const Round& done = out.rounds.back();
    if (done.winner >= 0) {
      const auto& win = done.candidates[static_cast<size_t>(done.winner)];
      final_model =
          ModelState{win.spec, win.campaign,
                     (fs::path(directory) / win.directory / "campaign" / "material.toml").string(),
                     win.directory, win.twin};
    }
    if (!next || !done.not_separable.empty()) break;
    model = *next;
  }
  out.stopped = stopRequested(o);
  if (out.stopped) return out;
  out.final_material = fs::relative(final_model.material, directory).string();
  out.final_twins = final_model.twins;
  out.gap_after = final_model.twins.gap;
  concludeVerdict(out);
  return out;
}

}  // namespace graintwin::diagnose
