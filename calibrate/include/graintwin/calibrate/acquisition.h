// Batches of proposals from a surrogate of the log misfit, for parallel workers.
//
// The surrogate models L(u) = ln(misfit(u) + shift): the chi-square misfit spans orders of
// magnitude between the design's far corners and the optimum, which a stationary GP fits badly,
// while its logarithm is smooth and nearly stationary; the shift (default 1, i.e. one unit of
// chi-square) keeps the log finite and stops the search resolving the misfit below the noise.
// The expected improvement is taken of the misfit itself under the GP's log-normal predictive
// (expectedImprovementLogNormal), so it is in misfit units and comparable with the run-to-run
// scatter (the stopping rule). The incumbent is the smallest GP mean at the evaluated points
// (the noisy-EI "plug-in"), not the smallest noisy value.
//
// A batch of q is built by the kriging believer (Ginsbourger, Le Riche and Carraro 2010):
// after each pick, the GP (same hyperparameters) is conditioned on its own mean at the pick,
// which zeroes the EI there and around it, and the next pick maximises the updated EI. Points
// still being simulated (pending) are fantasised the same way first; a proposal keeps a minimum
// distance from every point the believer holds (AcquisitionOptions::minimumSeparation). The EI
// is maximised by a
// deterministic multi-start: scrambled Sobol' candidates plus jittered copies of the best
// evaluated points, the best few polished by Nelder-Mead on ln EI.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "graintwin/calibrate/gaussian_process.h"

namespace graintwin::calibrate {

struct AcquisitionOptions {
  double shift = 1.0;           // L = ln(misfit + shift)
  int candidates = 1024;        // Sobol' candidates per pick
  int localCandidates = 64;     // jittered copies of the best evaluated points per pick
  double localJitter = 0.05;    // their normal jitter's sd, unit-cube units
  int polishStarts = 4;         // best candidates polished by Nelder-Mead
  int polishEvaluations = 150;  // per polish
  // No proposal closer than this (unit-cube distance) to an evaluated, pending or already
  // picked point: the believer alone lets a batch cluster where the mean is lowest, and runs of
  // a chaotic simulation that close apart differ by their seed, not their parameters.
  double minimumSeparation = 0.02;
};

struct Proposal {
  Eigen::VectorXd unit;              // where, unit cube
  double expectedImprovement = 0.0;  // when it was picked (after the earlier picks), misfit units
};

// The misfit surrogate's incumbent: min over the GP's inputs of exp(mean) - shift.
double incumbentMisfit(const GaussianProcess& logMisfit, double shift);

// EI (misfit units) at one point.
double misfitExpectedImprovement(const GaussianProcess& logMisfit, const Eigen::VectorXd& unit,
                                 double best, double shift);

// `count` proposals; `pending` rows are points already handed out and not yet finished.
// Deterministic for the same GP, pending points and seed.
std::vector<Proposal> proposeBatch(const GaussianProcess& logMisfit, const Eigen::MatrixXd& pending,
                                   int count, std::uint64_t seed,
                                   const AcquisitionOptions& options = {});

// The stopping rule: the largest expected improvement left is below `fraction` of the misfit's
// run-to-run scatter (misfitScatter), so another run would most likely gain less than a seed
// change moves the answer.
bool expectedGainBelowScatter(double expectedImprovement, double misfitScatter, double fraction);

}  // namespace graintwin::calibrate
