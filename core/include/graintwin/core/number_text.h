// A number as text for TOML values, --set overrides, file names and reports: the shortest form
// at `significant_digits` (17, the default: the double round-trips, as a --set value must;
// 60, 0.5, 1.25e-05).
#pragma once

#include <sstream>
#include <string>

namespace graintwin {

inline std::string numberText(double v, int significant_digits = 17) {
  std::ostringstream s;
  s.precision(significant_digits);
  s << v;
  return s.str();
}

}  // namespace graintwin
