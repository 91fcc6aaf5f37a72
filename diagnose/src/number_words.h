// Numbers as text in the diagnosis' files and words: 4 significant digits unless told (core's
// numberText; 17 digits round-trip, as a --set value must).
#pragma once

#include <string>

#include "graintwin/core/number_text.h"

namespace graintwin::diagnose {

inline std::string number(double v, int digits = 4) {
  return numberText(v, digits);
}

}  // namespace graintwin::diagnose
