// The parameters a calibration varies, each with its range and scale, and the map between
// their values and the unit cube [0, 1]^d in which every design, surrogate and sampler works.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace graintwin::calibrate {

enum class Scale {
  linear,  // u = (x - lo) / (hi - lo)
  log,     // u = ln(x / lo) / ln(hi / lo); needs lo > 0
};

struct Parameter {
  std::string name;  // the material key it sets, e.g. "particle_particle.rolling_friction"
  double lo = 0.0;   // lower bound, in the key's own SI unit
  double hi = 1.0;   // upper bound, same unit, hi > lo
  Scale scale = Scale::linear;
};

class ParameterSpace {
 public:
  // Throws InputError naming the parameter (its key) when a range is empty, reversed or not
  // finite, when a log scale has lo <= 0, or when a name is empty or repeated.
  explicit ParameterSpace(std::vector<Parameter> parameters);

  int dimension() const { return static_cast<int>(parameters_.size()); }
  const Parameter& parameter(int i) const { return parameters_.at(static_cast<size_t>(i)); }
  const std::vector<Parameter>& parameters() const { return parameters_; }
  // Index of the parameter called `name`; -1 if there is none.
  int indexOf(std::string_view name) const;

  // Values (each parameter's unit) to the unit cube; values outside the range map outside.
  Eigen::VectorXd toUnit(const Eigen::VectorXd& values) const;
  // Unit-cube coordinates to values; coordinates are clamped to [0, 1] first.
  Eigen::VectorXd fromUnit(const Eigen::VectorXd& unit) const;
  double toUnit(int i, double value) const;
  double fromUnit(int i, double unit) const;

 private:
  std::vector<Parameter> parameters_;
};

}  // namespace graintwin::calibrate
