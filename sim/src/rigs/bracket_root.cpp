#include "graintwin/sim/rigs/bracket_root.h"

#include <cmath>

namespace graintwin::sim::rigs {

namespace {

void keepBest(RootResult& r, double x, double fx) {
  r.evaluations.push_back({x, fx});
  if (r.evaluations.size() == 1 || std::abs(fx) < std::abs(r.fx)) {
    r.x = x;
    r.fx = fx;
  }
}

}  // namespace

RootResult bracketRoot(const std::function<double(double)>& f, double a, double b,
                       double f_tolerance, double x_tolerance, int max_evaluations) {
  RootResult r;
  double fa = f(a);
  keepBest(r, a, fa);
  double fb = f(b);
  keepBest(r, b, fb);
  r.bracketed = fa * fb <= 0;
  if (!r.bracketed) return r;
  int side = 0;  // the end kept by the last step: -1 a, +1 b
  while (static_cast<int>(r.evaluations.size()) < max_evaluations) {
    if (std::abs(r.fx) <= f_tolerance || std::abs(b - a) <= x_tolerance) {
      r.converged = true;
      return r;
    }
    const double c = (a * fb - b * fa) / (fb - fa);
    const double fc = f(c);
    keepBest(r, c, fc);
    if (fc == 0) {
      a = b = c;
    } else if (fc * fb > 0) {
      b = c;
      fb = fc;
      if (side == -1) fa *= 0.5;  // a kept twice in a row (Illinois)
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side == +1) fb *= 0.5;
      side = +1;
    }
  }
  r.converged = std::abs(r.fx) <= f_tolerance || std::abs(b - a) <= x_tolerance;
  return r;
}

}  // namespace graintwin::sim::rigs
