// What a calibration fits: one target per observable (a lab recording's value of one of the
// twin's metrics), with the measurement's uncertainty and the simulation's run-to-run scatter,
// and the scalar misfit the proposals minimise.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace graintwin::calibrate {

struct Target {
  Target() = default;
  Target(std::string name, double value, double measurementSd, double scatterSd,
         std::string observable = {})
      : name(std::move(name)),
        value(value),
        measurementSd(measurementSd),
        scatterSd(scatterSd),
        observable(std::move(observable)) {}

  std::string name;            // e.g. "slump-a.flank_angle_deg"
  double value = 0.0;          // the recording's value, in the observable's unit
  double measurementSd = 0.0;  // the recording's uncertainty, same unit, >= 0
  double scatterSd = 0.0;  // the simulation's run-to-run scatter (seed to seed), same unit, >= 0
  // The simulated quantity it is compared with, when several targets share one (repeat
  // recordings of the same test: one simulation, several piles). Targets with the same non-empty
  // observable share one surrogate (and its error, in the posterior) and need the same
  // scatterSd; a run reports the same value for each. Empty: its own.
  std::string observable;
  // Degrees of freedom of scatterSd (pooledScatter: sum of (n - 1) over the replicate groups);
  // 0: taken as known. Few seeds estimate a scatter poorly (3 seeds: 2 dof, the true sd may be
  // 2-3x the estimate), so the posterior widens it (posteriorVariance).
  int scatterDegreesOfFreedom = 0;
};

// For each target, the index of the first target with its observable (itself when its own).
std::vector<int> sharedObservableOf(const std::vector<Target>& targets);

// sigma_i^2 = measurementSd^2 + scatterSd^2: the variance a simulation at the true parameters
// differs from the recording by.
double totalVariance(const Target& target);
// The variance the posterior weighs the target with: measurementSd^2 + c scatterSd^2, with
// c = (t_0.975(nu) / z_0.975)^2 for nu = scatterDegreesOfFreedom >= 1 (1 for 0): the Gaussian
// likelihood's 95 % band then spans the Student-t band of a scatter estimated with nu dof
// (2 dof: c = 4.8; 10 dof: 1.29; 30: 1.09). The misfit that steers the proposals keeps
// totalVariance: the proposals, and so the runs, are unchanged; only the intervals widen.
double posteriorVariance(const Target& target);
// Throws graintwin::InputError naming the target when sigma_i is zero, a value is not finite, or
// targets sharing an observable state different scatters.
void validateTargets(const std::vector<Target>& targets);

// sum_i (observables_i - value_i)^2 / sigma_i^2: the chi-square misfit of one run.
double misfit(const std::vector<Target>& targets, const Eigen::VectorXd& observables);

// sum_i scatterSd_i^2 / sigma_i^2: how much the misfit of one run moves by its seed alone
// (its expected contribution); the unit of the stopping rule.
double misfitScatter(const std::vector<Target>& targets);

}  // namespace graintwin::calibrate
