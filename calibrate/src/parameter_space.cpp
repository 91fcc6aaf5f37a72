#include "graintwin/calibrate/parameter_space.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "graintwin/core/error.h"
#include "key_location.h"

namespace graintwin::calibrate {
namespace {

InputLocation locationOf(const Parameter& p) {
  return keyLocation(p.name);
}

std::string rangeText(const Parameter& p) {
  return std::to_string(p.lo) + ":" + std::to_string(p.hi);
}

void validate(const Parameter& p) {
  GT_REQUIRE_INPUT(!p.name.empty(), keyLocation("param"),
                   "a calibration parameter needs a name (the material key it sets)");
  GT_REQUIRE_INPUT(std::isfinite(p.lo) && std::isfinite(p.hi), locationOf(p),
                   "range " + rangeText(p) + " is not finite; expected LO:HI with finite numbers");
  GT_REQUIRE_INPUT(p.lo < p.hi, locationOf(p),
                   "range " + rangeText(p) + " is empty or reversed; expected LO < HI");
  GT_REQUIRE_INPUT(p.scale != Scale::log || p.lo > 0.0, locationOf(p),
                   "a log scale needs a positive lower bound, found range " + rangeText(p));
}

}  // namespace

ParameterSpace::ParameterSpace(std::vector<Parameter> parameters)
    : parameters_(std::move(parameters)) {
  GT_REQUIRE_INPUT(!parameters_.empty(), keyLocation("param"),
                   "a calibration needs at least one parameter");
  std::set<std::string> seen;
  for (const Parameter& p : parameters_) {
    validate(p);
    GT_REQUIRE_INPUT(seen.insert(p.name).second, locationOf(p),
                     "parameter given twice; each key may be calibrated once");
  }
}

int ParameterSpace::indexOf(std::string_view name) const {
  for (int i = 0; i < dimension(); ++i)
    if (parameters_[static_cast<size_t>(i)].name == name) return i;
  return -1;
}

double ParameterSpace::toUnit(int i, double value) const {
  const Parameter& p = parameter(i);
  if (p.scale == Scale::log) return std::log(value / p.lo) / std::log(p.hi / p.lo);
  return (value - p.lo) / (p.hi - p.lo);
}

double ParameterSpace::fromUnit(int i, double unit) const {
  const Parameter& p = parameter(i);
  const double u = std::clamp(unit, 0.0, 1.0);
  if (p.scale == Scale::log) return std::min(p.hi, p.lo * std::exp(u * std::log(p.hi / p.lo)));
  return std::min(p.hi, p.lo + u * (p.hi - p.lo));
}

Eigen::VectorXd ParameterSpace::toUnit(const Eigen::VectorXd& values) const {
  GT_ASSERT(values.size() == dimension());
  Eigen::VectorXd unit(dimension());
  for (int i = 0; i < dimension(); ++i) unit[i] = toUnit(i, values[i]);
  return unit;
}

Eigen::VectorXd ParameterSpace::fromUnit(const Eigen::VectorXd& unit) const {
  GT_ASSERT(unit.size() == dimension());
  Eigen::VectorXd values(dimension());
  for (int i = 0; i < dimension(); ++i) values[i] = fromUnit(i, unit[i]);
  return values;
}

}  // namespace graintwin::calibrate
