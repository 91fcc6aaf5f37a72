#include "graintwin/compare/comparison.h"

#include "graintwin/core/error.h"
#include "graintwin/core/utc_time.h"

namespace graintwin::compare {
namespace {

// "<what> only on the <side>" for groups one side has and the other lacks.
template <typename T>
void oneSided(const std::optional<T>& e, const std::optional<T>& s, const std::string& what,
              std::vector<std::string>& warnings) {
  if (e.has_value() != s.has_value())
    warnings.push_back(what + " only on the " + (e ? "experiment" : "simulation") +
                       " side: not compared");
}

std::optional<ProfileAlignment> profiles(const std::optional<PileData>& e,
                                         const std::optional<PileData>& s, const std::string& what,
                                         std::vector<std::string>& warnings) {
  if (!e || !s) return std::nullopt;
  oneSided(e->profile, s->profile, what + " profile", warnings);
  if (!e->profile || !s->profile) return std::nullopt;
  ProfileAlignment a = alignProfiles(*e->profile, *s->profile);
  if (!a.valid) warnings.push_back(what + " profiles: " + a.note);
  return a;
}

std::optional<ForceAlignment> force(const Observables& e, const Observables& s,
                                    const ForceAlignmentSettings& settings,
                                    std::vector<std::string>& warnings) {
  if (!e.hopper || !s.hopper) return std::nullopt;
  oneSided(e.hopper->force_time, s.hopper->force_time, "force_time", warnings);
  if (!e.hopper->force_time || !s.hopper->force_time) return std::nullopt;
  try {
    ForceAlignment a = alignForceTime(*e.hopper->force_time, *s.hopper->force_time, settings);
    for (const std::string& w : a.warnings) warnings.push_back("force alignment: " + w);
    return a;
  } catch (const InputError& error) {  // a signal too short to align: the rest is still compared
    warnings.push_back(std::string("force_time not compared: ") + error.what());
    return std::nullopt;
  }
}

// Metrics of one pair of sides (pile and hopper alignments included).
void compareSides(const Observables& e, const Observables& s, const CompareSettings& settings,
                  Comparison& c, bool primary) {
  std::vector<std::string> scratch;
  std::vector<std::string>& warnings = primary ? c.warnings : scratch;
  oneSided(e.pile, s.pile, "pile observables", warnings);
  oneSided(e.hopper, s.hopper, "hopper observables", warnings);
  auto pile = profiles(e.pile, s.pile, "pile", warnings);
  std::optional<ProfileAlignment> below;
  if (e.hopper && s.hopper)
    below = profiles(e.hopper->pile_below, s.hopper->pile_below, "pile below", warnings);
  auto f = force(e, s, settings.force, warnings);
  std::vector<Metric> metrics = computeMetrics(e, s, pile, below, f, settings.tolerances);
  if (!primary) {
    c.vision_error = std::move(metrics);
    return;
  }
  c.metrics = std::move(metrics);
  c.pile = std::move(pile);
  c.pile_below = std::move(below);
  c.force = std::move(f);
}

}  // namespace

size_t Comparison::count(Verdict v) const {
  size_t n = 0;
  for (const Metric& m : metrics) n += m.verdict == v;
  return n;
}

Comparison compareObservables(const Observables& experiment, const Observables& simulation,
                              const CompareSettings& settings,
                              const std::optional<Observables>& simulation_rendered) {
  Comparison c;
  c.experiment = experiment;
  c.simulation = simulation;
  c.simulation_rendered = simulation_rendered;
  c.tolerances = settings.tolerances;
  c.created_utc = utcTimestampNow();
  c.title = !settings.title.empty()
                ? settings.title
                : (experiment.provenance.source.empty() ? std::string("experiment")
                                                        : experiment.provenance.source) +
                      " vs simulation";
  compareSides(experiment, simulation, settings, c, true);
  if (simulation_rendered) compareSides(simulation, *simulation_rendered, settings, c, false);
  c.images = pairImages(experiment.images, simulation.images, settings.image_times,
                        settings.max_image_pairs);
  if (experiment.images.frames.empty() != simulation.images.frames.empty())
    c.warnings.push_back(std::string("images only on the ") +
                         (experiment.images.frames.empty() ? "simulation" : "experiment") +
                         " side: no image pairs");
  if (c.metrics.empty()) c.warnings.push_back("no quantity measured on both sides: no metrics");
  return c;
}

}  // namespace graintwin::compare
