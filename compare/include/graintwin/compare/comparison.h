// The whole comparison of one experiment with one simulation: alignments, metrics, image
// pairs, what the report and metrics.json are written from.
//
//   compare::Observables exp = ..., sim = ...;        // the twin pipeline fills both
//   compare::CompareSettings settings;
//   settings.tolerances = compare::readTolerancesFile("tolerances.toml");
//   compare::Comparison c = compare::compareObservables(exp, sim, settings);
//   compare::writeMetricsJson(c, dir + "/metrics.json");
//   compare::writeReport(c, dir + "/report.html");
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "graintwin/compare/family_verdict.h"
#include "graintwin/compare/force_alignment.h"
#include "graintwin/compare/image_pairing.h"
#include "graintwin/compare/metrics.h"
#include "graintwin/compare/observables.h"
#include "graintwin/compare/profile_alignment.h"
#include "graintwin/compare/replicate_band.h"
#include "graintwin/compare/tolerances.h"

namespace graintwin::compare {

struct CompareSettings {
  Tolerances tolerances;
  ForceAlignmentSettings force;
  std::vector<double> image_times;  // s after the release; empty = spread over the frames
  size_t max_image_pairs = 4;       // when image_times is empty
  std::string title;                // report title; "" = "<experiment source> vs simulation"
};

struct Comparison {
  std::string title;
  Observables experiment;
  Observables simulation;
  // The simulation measured a second way (rendered through the camera and run through the
  // same vision pipeline): its metrics against `simulation` are the vision method's own error.
  std::optional<Observables> simulation_rendered;
  std::optional<ProfileAlignment> pile;        // experiment.pile vs simulation.pile
  std::optional<ProfileAlignment> pile_below;  // hopper's pile below, both sides
  std::optional<ForceAlignment> force;         // hopper force_time, both sides
  std::vector<ImagePair> images;
  std::vector<Metric> metrics;       // simulation vs experiment
  std::vector<Metric> vision_error;  // rendered vs particles (empty without)
  Tolerances tolerances;
  std::vector<std::string> warnings;  // what could not be compared, doubtful alignments
  std::string created_utc;            // ISO-8601 time of the comparison
  // Simulation replicates (seeds) behind `simulation` (compareReplicates): 1 = one run, no
  // spread; with N >= 2 `simulation` is their mean and each metric carries its spread.
  size_t replicates = 1;
  std::optional<ReplicateBand> pile_band;        // the replicates' pile profiles (m)
  std::optional<ReplicateBand> pile_below_band;  // the replicates' piles below the hopper (m)
  std::optional<ReplicateBand> force_band;       // the replicates' platform forces (s, N)
  // With replicates: the verdict over all metrics at once (family_verdict.h).
  std::optional<FamilyVerdict> family;

  size_t count(Verdict v) const;  // metrics with that verdict
  // The recording's verdict: the family-wise one with replicates, else no metric failing.
  bool passed() const { return family ? family->passed : count(Verdict::fail) == 0; }
};

// Aligns whatever both sides carry, computes the metrics and pairs the images. A quantity on
// one side only, or a force signal too short to align, is listed in `warnings`, never an error;
// malformed profiles (unequal lengths, x not increasing) are InputErrors.
Comparison compareObservables(const Observables& experiment, const Observables& simulation,
                              const CompareSettings& settings = {},
                              const std::optional<Observables>& simulation_rendered = {});

}  // namespace graintwin::compare
