// What a calibration fits: one target per observable (a lab recording's value of one of the
// twin's metrics), with the measurement's uncertainty and the simulation's run-to-run scatter,
// and the scalar misfit the proposals minimise.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace graintwin::calibrate {

struct Target {
  std::string name;            // e.g. "slump-a.flank_angle_deg"
  double value = 0.0;          // the recording's value, in the observable's unit
  double measurementSd = 0.0;  // the recording's uncertainty, same unit, >= 0
  double scatterSd = 0.0;  // the simulation's run-to-run scatter (seed to seed), same unit, >= 0
};

// sigma_i^2 = measurementSd^2 + scatterSd^2: the variance a simulation at the true parameters
// differs from the recording by. Throws graintwin::InputError naming the target if it is zero.
double totalVariance(const Target& target);
void validateTargets(const std::vector<Target>& targets);

// sum_i (observables_i - value_i)^2 / sigma_i^2: the chi-square misfit of one run.
double misfit(const std::vector<Target>& targets, const Eigen::VectorXd& observables);

// sum_i scatterSd_i^2 / sigma_i^2: how much the misfit of one run moves by its seed alone
// (its expected contribution); the unit of the stopping rule.
double misfitScatter(const std::vector<Target>& targets);

}  // namespace graintwin::calibrate
