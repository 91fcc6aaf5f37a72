// A number as text for TOML values, overrides and report parameters (shortest form at the
// given significant digits: 60, 0.5, 1.25e-05).
#pragma once

#include <sstream>
#include <string>

namespace graintwin::twin {

inline std::string numberText(double v, int significant_digits = 17) {
  std::ostringstream s;
  s.precision(significant_digits);
  s << v;
  return s.str();
}

}  // namespace graintwin::twin
