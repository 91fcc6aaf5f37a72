// Which parameters the observables pin down, in plain words.
//
// From the posterior in unit-cube coordinates (where every parameter's range has length 1):
//  - a pair whose posterior correlation |r| exceeds `correlationLimit` is not separately
//    identifiable: the data fix one combination of the two (the pair covariance's
//    minor eigenvector, stated in the parameters' own units) and leave the other free;
//  - a ridge: the covariance's largest eigenvalue is `ridgeRatio` times its smallest and its
//    95 % extent along that direction covers more than `ridgeFraction` of the cube's chord
//    there (reported when not already explained by a flagged pair);
//  - a parameter whose 95 % interval spans more than `unconstrainedFraction` of its range is
//    not constrained at all.
// The sensitivities (d mu_i / d u_j at the best point, each divided by its target's sigma_i)
// say why: every observable moves the pair in the same ratio. An observable (of another rig,
// given as a candidate) whose sensitivity has a large component along the free direction would
// separate them; the verdict names the best candidates.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "graintwin/calibrate/objective.h"
#include "graintwin/calibrate/parameter_space.h"
#include "graintwin/calibrate/posterior.h"
#include "graintwin/calibrate/surrogate.h"

namespace graintwin::calibrate {

struct Sensitivities {
  std::vector<std::string> observables;  // one name per row
  Eigen::MatrixXd jacobian;              // rows: observables; columns: parameters;
                                         // (d mu_i / d u_j) / sigma_i, per unit range
};

// The surrogates' mean gradients at `unit`, divided by each target's sqrt(totalVariance); a
// surrogate shared by several targets gives one row, named by their observable.
Sensitivities sensitivitiesAt(const std::vector<const Surrogate*>& surrogates,
                              const std::vector<Target>& targets, const Eigen::VectorXd& unit);

enum class VerdictKind { correlatedPair, ridge, unconstrained };

struct Verdict {
  VerdictKind kind = VerdictKind::correlatedPair;
  std::vector<int> parameters;    // indices into the parameter space
  double correlation = 0.0;       // correlatedPair: the posterior correlation
  Eigen::VectorXd freeDirection;  // unit-cube direction the data leave free (norm 1)
  std::vector<std::string> separatingCandidates;  // candidate observables that would separate
  std::string text;                               // the verdict in plain words
};

struct IdentifiabilityOptions {
  double correlationLimit = 0.9;
  double ridgeRatio = 100.0;  // eigenvalue ratio (sd ratio 10)
  double ridgeFraction = 0.5;
  double unconstrainedFraction = 0.75;
  double separatingShare = 0.3;  // a candidate separates when |s . v| / |s| exceeds this
};

// Empty when every parameter is identified. `candidates` may be empty.
std::vector<Verdict> identifiabilityVerdicts(const ParameterSpace& space,
                                             const Posterior& posterior,
                                             const Sensitivities& sensitivities,
                                             const Sensitivities& candidates = {},
                                             const IdentifiabilityOptions& options = {});

}  // namespace graintwin::calibrate
