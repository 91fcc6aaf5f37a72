#include "graintwin/vision/line_fit.h"

#include <cmath>

#include "graintwin/core/error.h"

namespace graintwin::vision {

LineFit fitLine(std::span<const double> x, std::span<const double> y) {
  GT_ASSERT(x.size() == y.size());
  LineFit f;
  const double n = static_cast<double>(x.size());
  f.points = static_cast<int>(x.size());
  if (x.size() < 3) return f;
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 0) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ssr = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - f.intercept - f.slope * x[i];
    ssr += r * r;
  }
  f.rms_residual = std::sqrt(ssr / n);
  f.angle = std::atan(f.slope);
  f.angle_stderr = std::sqrt(ssr / (n - 2) / sxx) / (1 + f.slope * f.slope);
  f.valid = true;
  return f;
}

}  // namespace graintwin::vision
