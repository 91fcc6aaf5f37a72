// An InputLocation that names only a key (a parameter or an observable). Internal.
#pragma once

#include <string>

#include "graintwin/core/error.h"

namespace graintwin::calibrate {

inline InputLocation keyLocation(std::string key) {
  InputLocation where;
  where.key = std::move(key);
  return where;
}

}  // namespace graintwin::calibrate
