#include "lbfgs.h"

#include <cmath>
#include <deque>

namespace graintwin::calibrate {
namespace {

struct Pair {
  Eigen::VectorXd s, y;
  double rho;
};

// Two-loop recursion: the quasi-Newton direction -H g.
Eigen::VectorXd direction(const std::deque<Pair>& history, const Eigen::VectorXd& gradient) {
  Eigen::VectorXd q = gradient;
  std::vector<double> alpha(history.size());
  for (size_t i = history.size(); i-- > 0;) {
    alpha[i] = history[i].rho * history[i].s.dot(q);
    q -= alpha[i] * history[i].y;
  }
  if (!history.empty()) {
    const Pair& last = history.back();
    q *= last.s.dot(last.y) / last.y.squaredNorm();
  }
  for (size_t i = 0; i < history.size(); ++i) {
    const double beta = history[i].rho * history[i].y.dot(q);
    q += (alpha[i] - beta) * history[i].s;
  }
  return -q;
}

}  // namespace

LbfgsResult minimiseLbfgs(const ValueAndGradient& f, Eigen::VectorXd start,
                          const LbfgsOptions& options) {
  LbfgsResult result{start, 0.0, 0};
  Eigen::VectorXd gradient(start.size());
  result.value = f(result.x, gradient);
  if (!std::isfinite(result.value)) return result;
  std::deque<Pair> history;
  Eigen::VectorXd trialGradient(start.size());
  for (; result.iterations < options.maxIterations; ++result.iterations) {
    if (gradient.lpNorm<Eigen::Infinity>() < options.gradientTolerance) break;
    Eigen::VectorXd d = direction(history, gradient);
    double slope = d.dot(gradient);
    if (!(slope < 0.0)) {  // not a descent direction: restart from steepest descent
      history.clear();
      d = -gradient;
      slope = d.dot(gradient);
    }
    double step = history.empty() ? std::min(1.0, 1.0 / gradient.lpNorm<Eigen::Infinity>()) : 1.0;
    double trialValue = 0.0;
    Eigen::VectorXd trial;
    bool accepted = false;
    for (int backtrack = 0; backtrack < 40; ++backtrack, step *= 0.5) {
      trial = result.x + step * d;
      trialValue = f(trial, trialGradient);
      if (std::isfinite(trialValue) && trialValue <= result.value + 1e-4 * step * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    Pair pair{trial - result.x, trialGradient - gradient, 0.0};
    const double curvature = pair.s.dot(pair.y);
    const double decrease = result.value - trialValue;
    result.x = trial;
    gradient = trialGradient;
    const double previous = result.value;
    result.value = trialValue;
    if (curvature > 1e-12 * pair.s.norm() * pair.y.norm()) {
      pair.rho = 1.0 / curvature;
      history.push_back(std::move(pair));
      if (static_cast<int>(history.size()) > options.memory) history.pop_front();
    }
    if (decrease <= options.valueTolerance * std::max(1.0, std::abs(previous))) break;
  }
  return result;
}

}  // namespace graintwin::calibrate
