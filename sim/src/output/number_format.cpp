#include "graintwin/sim/output/number_format.h"

#include <charconv>

namespace graintwin::sim {

std::string formatDouble(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

}  // namespace graintwin::sim
