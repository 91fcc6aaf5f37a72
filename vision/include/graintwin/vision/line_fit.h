// Ordinary least-squares line y = intercept + slope x with the standard error of its angle.
#pragma once

#include <span>

namespace graintwin::vision {

struct LineFit {
  double slope = 0;         // -, dy/dx
  double intercept = 0;     // same unit as y, at x = 0
  double angle = 0;         // rad, atan(slope), signed
  double angle_stderr = 0;  // rad, from the residuals: stderr(slope) / (1 + slope^2)
  double rms_residual = 0;  // same unit as y
  int points = 0;           // -, points in the fit
  bool valid = false;       // at least 3 points with spread in x
};

LineFit fitLine(std::span<const double> x, std::span<const double> y);

}  // namespace graintwin::vision
