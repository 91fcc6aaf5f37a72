// Numbers as text in the diagnosis' files and words: `digits` significant digits (17: the
// double round-trips, as a --set value must).
#pragma once

#include <sstream>
#include <string>

namespace graintwin::diagnose {

inline std::string number(double v, int digits = 4) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace graintwin::diagnose
