// Shorthands for the InputLocation of an image file or a configuration key / CLI option.
#pragma once

#include <string>

#include "graintwin/core/error.h"

namespace graintwin::vision {

inline InputLocation atFile(const std::string& file) {
  InputLocation l;
  l.file = file;
  return l;
}

inline InputLocation atKey(const std::string& key) {
  InputLocation l;
  l.key = key;
  return l;
}

}  // namespace graintwin::vision
