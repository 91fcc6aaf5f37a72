// The chi-square distribution's upper tail, for the adequacy test (docs/diagnose.md): the
// probability that a sum of `dof` squared standard normal variables exceeds x.
#pragma once

namespace graintwin::diagnose {

// Q(a, x) = Gamma(a, x) / Gamma(a), the regularised upper incomplete gamma function, for a > 0
// and x >= 0: a power series below x = a + 1, Lentz's continued fraction above it (both to a
// relative 1e-14).
double upperIncompleteGammaRatio(double a, double x);

// P(X >= x) for X ~ chi-square with `dof` > 0 degrees of freedom: Q(dof / 2, x / 2).
double chiSquareSurvival(double x, double dof);

}  // namespace graintwin::diagnose
