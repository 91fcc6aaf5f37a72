// The check of numeric command-line values that CLI11's validators let through: CLI::Range and
// CLI::PositiveNumber pass NaN, and values such as 1e308 pass and overflow on the way to SI
// units. Header-only: cmd_vision.cpp is also compiled into test_vision_cli, without the app.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "graintwin/core/config.h"
#include "graintwin/core/error.h"

namespace graintwin::app {

// `value` given to `option` must be a finite number in `range`, else InputError naming the
// option (exit code 2). `expected` says what the range means when there is more to it than its
// bounds ("a row of the 400 x 300 px image").
inline void requireNumber(double value, const std::string& option, Range range,
                          const std::string& expected = "") {
  if (std::isfinite(value) && range.contains(value)) return;
  std::ostringstream s;
  s << "expected a finite number in " << range.describe();
  if (!expected.empty()) s << " (" << expected << ")";
  s << ", found " << value;
  GT_INPUT_ERROR((InputLocation{"", 0, 0, option}), s.str());
}

}  // namespace graintwin::app
