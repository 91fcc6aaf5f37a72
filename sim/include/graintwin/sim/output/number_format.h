// Numbers in text outputs (CSV, VTK collections): the shortest text that reads back to exactly
// the same double.
#pragma once

#include <string>

namespace graintwin::sim {

// Shortest round-trip text of `value` ("nan", "inf", "-inf" for non-finite values).
std::string formatDouble(double value);

}  // namespace graintwin::sim
