#include "nelder_mead.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace graintwin::calibrate {
namespace {

Eigen::VectorXd clampToCube(Eigen::VectorXd x) {
  return x.cwiseMax(0.0).cwiseMin(1.0);
}

struct Vertex {
  Eigen::VectorXd x;
  double value;
};

}  // namespace

NelderMeadResult minimiseNelderMeadInCube(const std::function<double(const Eigen::VectorXd&)>& f,
                                          const Eigen::VectorXd& start, double initialStep,
                                          int maxEvaluations) {
  const auto d = start.size();
  int evaluations = 0;
  auto evaluate = [&](const Eigen::VectorXd& x) {
    ++evaluations;
    return f(x);
  };
  std::vector<Vertex> simplex;
  const Eigen::VectorXd origin = clampToCube(start);
  simplex.push_back({origin, evaluate(origin)});
  for (Eigen::Index j = 0; j < d; ++j) {
    Eigen::VectorXd x = origin;
    x[j] += x[j] + initialStep <= 1.0 ? initialStep : -initialStep;
    simplex.push_back({x, evaluate(x)});
  }
  auto byValue = [](const Vertex& a, const Vertex& b) { return a.value < b.value; };
  while (evaluations < maxEvaluations) {
    std::stable_sort(simplex.begin(), simplex.end(), byValue);
    Vertex& worst = simplex.back();
    if (simplex.back().value - simplex.front().value <=
        1e-12 * (1.0 + std::abs(simplex.front().value)))
      break;
    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(d);
    for (size_t i = 0; i + 1 < simplex.size(); ++i) centroid += simplex[i].x;
    centroid /= static_cast<double>(d);
    const Eigen::VectorXd reflected = clampToCube(centroid + (centroid - worst.x));
    const double reflectedValue = evaluate(reflected);
    if (reflectedValue < simplex.front().value) {
      const Eigen::VectorXd expanded = clampToCube(centroid + 2.0 * (centroid - worst.x));
      const double expandedValue = evaluate(expanded);
      worst = expandedValue < reflectedValue ? Vertex{expanded, expandedValue}
                                             : Vertex{reflected, reflectedValue};
    } else if (reflectedValue < simplex[simplex.size() - 2].value) {
      worst = {reflected, reflectedValue};
    } else {
      const Eigen::VectorXd contracted = centroid + 0.5 * (worst.x - centroid);
      const double contractedValue = evaluate(contracted);
      if (contractedValue < worst.value) {
        worst = {contracted, contractedValue};
      } else {  // shrink towards the best vertex
        for (size_t i = 1; i < simplex.size(); ++i) {
          simplex[i].x = simplex.front().x + 0.5 * (simplex[i].x - simplex.front().x);
          simplex[i].value = evaluate(simplex[i].x);
        }
      }
    }
  }
  const auto best = std::min_element(simplex.begin(), simplex.end(), byValue);
  return {best->x, best->value};
}

}  // namespace graintwin::calibrate
