// A root of a monotone function on a bracket, by the Illinois variant of regula falsi (the
// secant through the bracket's ends, with the stale end's value halved so that the bracket
// shrinks from both sides): superlinear on smooth functions, never leaves the bracket.
#pragma once

#include <functional>
#include <vector>

namespace graintwin::sim::rigs {

struct RootEvaluation {
  double x = 0;   // argument
  double fx = 0;  // f(x)
};

struct RootResult {
  double x = 0;            // the root estimate (the evaluated point with the smallest |f|)
  double fx = 0;           // f(x)
  bool bracketed = false;  // f(low) and f(high) had opposite signs (or one was 0)
  bool converged = false;  // |f(x)| <= f_tolerance, or the bracket narrower than x_tolerance
  std::vector<RootEvaluation> evaluations;  // in order, the two ends first
};

// Finds x in [low, high] with |f(x)| <= f_tolerance (or a bracket narrower than x_tolerance)
// within max_evaluations calls of f. Not bracketed: returns after the two ends.
RootResult bracketRoot(const std::function<double(double)>& f, double low, double high,
                       double f_tolerance, double x_tolerance, int max_evaluations);

}  // namespace graintwin::sim::rigs
