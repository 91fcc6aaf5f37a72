// Numbers as text for the campaign's arguments, files and report: `digits` significant digits
// (17: the double round-trips, as a --set value must).
#pragma once

#include <sstream>
#include <string>

namespace graintwin::calibrate {

inline std::string numberText(double v, int digits = 17) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace graintwin::calibrate
